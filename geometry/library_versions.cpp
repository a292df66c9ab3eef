#include "geometry/library_versions.h"

#include <Eigen/Core>

namespace rrrt::geometry {

std::vector<std::pair<std::string, std::string>> library_versions() {
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("CGAL", cgal::cgal_version());
  out.emplace_back("Eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                std::to_string(EIGEN_MINOR_VERSION));
#if RRRT_WITH_FCL
  out.emplace_back("FCL", fcl::fcl_version());
#endif
#if RRRT_WITH_BULLET
  out.emplace_back("Bullet", bullet::bullet_version());
#endif
#if RRRT_WITH_ASSIMP
  out.emplace_back("assimp", assimp::assimp_version());
#endif
  return out;
}

}  // namespace rrrt::geometry

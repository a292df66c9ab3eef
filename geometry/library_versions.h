#pragma once
// The versions of the libraries rrrt::geometry was built with, each told by
// the library's own headers or calls inside its quarantine folder (FCL's and
// Bullet's by their modules, which asking opens).
#include <string>
#include <utility>
#include <vector>

namespace rrrt::geometry {

/// (library, version): CGAL, Eigen, and FCL, Bullet and assimp where this build has them.
std::vector<std::pair<std::string, std::string>> library_versions();

namespace cgal {
std::string cgal_version();  ///< geometry/cgal/library_version.cpp
}
namespace fcl {
std::string fcl_version();  ///< from the rrrt_fcl module (builds with RRRT_WITH_FCL)
}
namespace bullet {
std::string bullet_version();  ///< from the rrrt_bullet module (builds with RRRT_WITH_BULLET)
}
namespace assimp {
std::string assimp_version();  ///< geometry/assimp/library_version.cpp (builds with RRRT_WITH_ASSIMP)
}

}  // namespace rrrt::geometry

// make_collision_backend: the backends by name.
#include "geometry/cgal/cgal_backend.h"
#include "geometry/collision_backend.h"
#include "geometry/input_error.h"
#if RRRT_WITH_FCL
#include "geometry/fcl/fcl_backend.h"
#endif
#if RRRT_WITH_BULLET
#include "geometry/bullet/bullet_backend.h"
#endif

namespace rrrt::geometry {

std::vector<std::string> collision_backend_names() {
  std::vector<std::string> names{"cgal"};
#if RRRT_WITH_FCL
  names.emplace_back("fcl");
#endif
#if RRRT_WITH_BULLET
  names.emplace_back("bullet");
#endif
  return names;
}

std::unique_ptr<CollisionBackend> make_collision_backend(const std::string& name, const Scene& scene) {
  if (name == "cgal") return make_cgal_backend(scene);
#if RRRT_WITH_FCL
  if (name == "fcl") return make_fcl_backend(scene);
#else
  if (name == "fcl")
    throw InputError("collision backend 'fcl' is not in this build (configured with RRRT_WITH_FCL=OFF)");
#endif
#if RRRT_WITH_BULLET
  if (name == "bullet") return make_bullet_backend(scene);
#else
  if (name == "bullet")
    throw InputError("collision backend 'bullet' is not in this build (configured with RRRT_WITH_BULLET=OFF)");
#endif
  std::string known;
  for (const auto& n : collision_backend_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown collision backend '" + name + "', expected one of: " + known);
}

}  // namespace rrrt::geometry

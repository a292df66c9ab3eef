// make_collision_backend: the backends by name.
#include "geometry/cgal/cgal_backend.h"
#include "geometry/collision_backend.h"
#include "geometry/input_error.h"
#if RRRT_WITH_FCL
#include "geometry/fcl/fcl_backend.h"
#endif

namespace rrrt::geometry {

std::vector<std::string> collision_backend_names() {
#if RRRT_WITH_FCL
  return {"cgal", "fcl"};
#else
  return {"cgal"};
#endif
}

std::unique_ptr<CollisionBackend> make_collision_backend(const std::string& name, const Scene& scene) {
  if (name == "cgal") return make_cgal_backend(scene);
#if RRRT_WITH_FCL
  if (name == "fcl") return make_fcl_backend(scene);
#else
  if (name == "fcl")
    throw InputError("collision backend 'fcl' is not in this build (configured with RRRT_WITH_FCL=OFF)");
#endif
  std::string known;
  for (const auto& n : collision_backend_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown collision backend '" + name + "', expected one of: " + known);
}

}  // namespace rrrt::geometry

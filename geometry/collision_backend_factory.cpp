// make_collision_backend: the backends by name; the approximate ones from
// their modules (geometry/backend_module.h).
#include "geometry/backend_module.h"
#include "geometry/cgal/cgal_backend.h"
#include "geometry/collision_backend.h"
#include "geometry/input_error.h"
#include "geometry/library_versions.h"
#include "geometry/module_path.h"

#include <memory>

namespace rrrt::geometry {

namespace {

// An approximate backend's module: how to find it and its entry points.
struct BackendModule {
  const char* backend;
  bool built;
  const char* env_var;
  const char* file_name;
  const char* install_dir;
  const char* make_entry;
  const char* version_entry;
  const char* option;  // the build option that leaves it out
};

constexpr BackendModule kFcl{"fcl",
                             RRRT_WITH_FCL != 0,
                             "RRRT_FCL_MODULE",
                             RRRT_FCL_FILE_NAME,
                             RRRT_FCL_INSTALL_DIR,
                             "rrrt_fcl_make_backend",
                             "rrrt_fcl_version",
                             "RRRT_WITH_FCL"};
constexpr BackendModule kBullet{"bullet",
                                RRRT_WITH_BULLET != 0,
                                "RRRT_BULLET_MODULE",
                                RRRT_BULLET_FILE_NAME,
                                RRRT_BULLET_INSTALL_DIR,
                                "rrrt_bullet_make_backend",
                                "rrrt_bullet_version",
                                "RRRT_WITH_BULLET"};

LoadedModule open(const BackendModule& m) {
  return load_module(m.env_var, m.file_name, m.install_dir, {m.make_entry, m.version_entry},
                     std::string("collision backend '") + m.backend + "': cannot load its module (set " + m.env_var +
                         " to its path);");
}

// The module opened once (thread-safe), or why it could not be.
const LoadedModule& loaded(const BackendModule& m) {
  if (&m == &kFcl) {
    static const LoadedModule fcl = open(kFcl);
    return fcl;
  }
  static const LoadedModule bullet = open(kBullet);
  return bullet;
}

std::unique_ptr<CollisionBackend> make_from_module(const BackendModule& m, const Scene& scene) {
  if (!m.built)
    throw InputError(std::string("collision backend '") + m.backend + "' is not in this build (configured with " +
                     m.option + "=OFF)");
  const LoadedModule& module = loaded(m);
  if (!module.loaded()) throw InputError(module.error);
  return std::unique_ptr<CollisionBackend>(reinterpret_cast<MakeBackendEntryPoint>(module.symbols[0])(&scene));
}

std::string version_from_module(const BackendModule& m) {
  const LoadedModule& module = loaded(m);
  if (!module.loaded()) return "(module not found)";
  std::string text;
  reinterpret_cast<BackendVersionEntryPoint>(module.symbols[1])(&text);
  return text;
}

}  // namespace

std::vector<std::string> collision_backend_names() {
  std::vector<std::string> names{"cgal"};
  for (const BackendModule* m : {&kFcl, &kBullet})
    if (m->built) names.emplace_back(m->backend);
  return names;
}

std::unique_ptr<CollisionBackend> make_collision_backend(const std::string& name, const Scene& scene) {
  if (name == "cgal") return make_cgal_backend(scene);
  for (const BackendModule* m : {&kFcl, &kBullet})
    if (name == m->backend) return make_from_module(*m, scene);
  std::string known;
  for (const auto& n : collision_backend_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown collision backend '" + name + "', expected one of: " + known);
}

std::string fcl::fcl_version() { return version_from_module(kFcl); }
std::string bullet::bullet_version() { return version_from_module(kBullet); }

}  // namespace rrrt::geometry

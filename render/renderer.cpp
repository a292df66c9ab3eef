// render(): draws through the OSMesa module, opened on the first call (see
// render/osmesa/osmesa_module.h for why it is a module).
#include "render/renderer.h"

#include "render/osmesa/osmesa_module.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace rrrt::render {

namespace {

std::string folder_of(const std::string& file) {
  const auto slash = file.rfind('/');
  return slash == std::string::npos ? "." : file.substr(0, slash);
}

/// Where the module may be, in order: $RRRT_OSMESA_MODULE alone if set;
/// else PREFIX/LIBDIR/rrrt/ found from the program (PREFIX/bin/rrrt) or from
/// the object holding this code, the Python package's compiled module
/// (PREFIX/lib/python3.X/dist-packages/rrrt/_rrrt.*.so), or beside that
/// module (a package pip installed). A build tree has the same layout
/// (build/apps/rrrt, build/apps/python/rrrt/_rrrt.*.so and the module in
/// build/LIBDIR/rrrt/), so no path of it is compiled in.
std::vector<std::string> module_candidates() {
  if (const char* path = std::getenv("RRRT_OSMESA_MODULE"); path && *path) return {path};
  std::vector<std::string> out;
  const std::string installed = "/../" RRRT_OSMESA_INSTALL_DIR "/" RRRT_OSMESA_FILE_NAME;
  std::vector<char> exe(4096);
  const ssize_t n = readlink("/proc/self/exe", exe.data(), exe.size() - 1);
  if (n > 0) out.push_back(folder_of(std::string(exe.data(), static_cast<std::size_t>(n))) + installed);
  Dl_info self{};
  const bool found = dladdr(reinterpret_cast<void*>(&folder_of), &self) && self.dli_fname;
  if (found && std::string(self.dli_fname).find('/') != std::string::npos) {
    const std::string package = folder_of(self.dli_fname);
    out.push_back(package + "/" RRRT_OSMESA_FILE_NAME);  // pip's install
    out.push_back(package + "/../../.." + installed);    // PREFIX/lib/python3.X/dist-packages/rrrt
    out.push_back(package + "/../.." + installed);       // build/apps/python/rrrt
  }
  return out;
}

struct LoadedModule {
  OsmesaEntryPoint entry = nullptr;
  OsmesaSequenceEntryPoint sequence = nullptr;
  std::string error;  ///< why it could not be loaded (entry null)
};

LoadedModule load_module() {
  LoadedModule m;
#if RRRT_WITH_OSMESA
  m.error = "render: cannot load the OSMesa renderer module (set RRRT_OSMESA_MODULE to its path);";
#else
  m.error =
      "render: this build leaves out the OSMesa renderer (RRRT_WITH_OSMESA=OFF); set RRRT_OSMESA_MODULE to a "
      "module built elsewhere;";
#endif
  for (const auto& path : module_candidates()) {
    // Never closed: Mesa and LLVM do not support being unloaded.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      m.error += " " + (why ? std::string(why) : path + ": dlopen failed") + ";";
      continue;
    }
    void* entry = dlsym(handle, kOsmesaEntryPoint);
    void* sequence = dlsym(handle, kOsmesaSequenceEntryPoint);
    if (entry && sequence) {
      m.entry = reinterpret_cast<OsmesaEntryPoint>(entry);
      m.sequence = reinterpret_cast<OsmesaSequenceEntryPoint>(sequence);
      return m;
    }
    m.error += " " + path + ": no symbol " + (entry ? kOsmesaSequenceEntryPoint : kOsmesaEntryPoint) + ";";
  }
  return m;
}

const LoadedModule& module() {
  static const LoadedModule loaded = load_module();  // thread-safe, once
  return loaded;
}

}  // namespace

Image render(const RenderScene& scene, const Camera& camera) {
  CameraView unused;
  return render(scene, camera, unused);
}

Image render(const RenderScene& scene, const Camera& camera, CameraView& view_out) {
  const LoadedModule& m = module();
  if (!m.entry) throw std::runtime_error(m.error);
  Image image;
  m.entry(&scene, &camera, &view_out, &image);
  return image;
}

void render_sequence(std::size_t count, const FrameSource& source, const FrameSink& sink) {
  const LoadedModule& m = module();
  if (!m.sequence) throw std::runtime_error(m.error);
  m.sequence(count, &source, &sink);
}

}  // namespace rrrt::render

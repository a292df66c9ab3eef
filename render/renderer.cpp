// render(): draws through the OSMesa module, opened on the first call (see
// render/osmesa/osmesa_module.h for why it is a module).
#include "render/renderer.h"

#include "render/module_path.h"
#include "render/osmesa/osmesa_module.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace rrrt::render {

namespace {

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
  std::vector<void*> found;
  if (open_module(module_candidates("RRRT_OSMESA_MODULE", RRRT_OSMESA_FILE_NAME, RRRT_OSMESA_INSTALL_DIR),
                  {kOsmesaEntryPoint, kOsmesaSequenceEntryPoint}, found, m.error)) {
    m.entry = reinterpret_cast<OsmesaEntryPoint>(found[0]);
    m.sequence = reinterpret_cast<OsmesaSequenceEntryPoint>(found[1]);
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

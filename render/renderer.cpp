// render(): draws through the OSMesa module, opened on the first call (see
// render/osmesa/osmesa_module.h for why it is a module).
#include "render/renderer.h"

#include "geometry/module_path.h"
#include "render/osmesa/osmesa_module.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace rrrt::render {

namespace {

const geometry::LoadedModule& module() {
#if RRRT_WITH_OSMESA
  const char* missing = "render: cannot load the OSMesa renderer module (set RRRT_OSMESA_MODULE to its path);";
#else
  const char* missing =
      "render: this build leaves out the OSMesa renderer (RRRT_WITH_OSMESA=OFF); set RRRT_OSMESA_MODULE to a "
      "module built elsewhere;";
#endif
  static const geometry::LoadedModule loaded =  // thread-safe, once
      geometry::load_module("RRRT_OSMESA_MODULE", RRRT_OSMESA_FILE_NAME, RRRT_OSMESA_INSTALL_DIR,
                            {kOsmesaEntryPoint, kOsmesaSequenceEntryPoint}, missing);
  return loaded;
}

}  // namespace

Image render(const RenderScene& scene, const Camera& camera) {
  CameraView unused;
  return render(scene, camera, unused);
}

Image render(const RenderScene& scene, const Camera& camera, CameraView& view_out) {
  const geometry::LoadedModule& m = module();
  if (!m.loaded()) throw std::runtime_error(m.error);
  Image image;
  reinterpret_cast<OsmesaEntryPoint>(m.symbols[0])(&scene, &camera, &view_out, &image);
  return image;
}

void render_sequence(std::size_t count, const FrameSource& source, const FrameSink& sink) {
  const geometry::LoadedModule& m = module();
  if (!m.loaded()) throw std::runtime_error(m.error);
  reinterpret_cast<OsmesaSequenceEntryPoint>(m.symbols[1])(count, &source, &sink);
}

}  // namespace rrrt::render

#include "common/build_info.h"

#include "geometry/library_versions.h"
#include "planning/ompl/ompl_bridge.h"
#include "render/video_encoder.h"
#include "rrrt_revision.h"

namespace rrrt::app {

const BuildInfo& build_info() {
  static const BuildInfo info = [] {
    BuildInfo b{RRRT_VERSION, RRRT_REVISION, geometry::library_versions()};
    b.libraries.emplace_back("OMPL", ompl_bridge::ompl_version());
    if (const std::string ffmpeg = render::video_library_version(); !ffmpeg.empty())
      b.libraries.emplace_back("FFmpeg", ffmpeg);
    return b;
  }();
  return info;
}

std::string version_text() {
  const BuildInfo& b = build_info();
  std::string text = "rrrt " + b.version + " (revision " + b.revision + ")\n";
  for (const auto& [library, version] : b.libraries) text += "  " + library + " " + version + "\n";
  return text;
}

}  // namespace rrrt::app

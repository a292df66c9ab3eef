#include "common/build_info.h"

#include "geometry/library_versions.h"
#include "planning/ompl/ompl_bridge.h"
#include "render/video_encoder.h"
#include "rrrt_revision.h"

namespace rrrt::app {

const BuildInfo& build_info() {
  static const BuildInfo info{RRRT_VERSION, RRRT_REVISION};
  return info;
}

std::vector<std::pair<std::string, std::string>> linked_libraries() {
  auto libraries = geometry::library_versions();
  libraries.emplace_back("OMPL", ompl_bridge::ompl_version());
  if (const std::string ffmpeg = render::video_library_version(); !ffmpeg.empty())
    libraries.emplace_back("FFmpeg", ffmpeg);
  return libraries;
}

std::string version_text() {
  const BuildInfo& b = build_info();
  std::string text = "rrrt " + b.version + " (revision " + b.revision + ")\n";
  for (const auto& [library, version] : linked_libraries()) text += "  " + library + " " + version + "\n";
  return text;
}

}  // namespace rrrt::app

#include "common/build_info.h"

#include "geometry/library_versions.h"
#include "planning/ompl/ompl_bridge.h"
#include "rrrt_revision.h"

namespace rrrt::app {

const BuildInfo& build_info() {
  static const BuildInfo info = [] {
    BuildInfo b{RRRT_VERSION, RRRT_REVISION, geometry::library_versions()};
    b.libraries.emplace_back("OMPL", ompl_bridge::ompl_version());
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

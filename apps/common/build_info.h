#pragma once
// What this build of rrrt is: its version, the revision it was built from
// (captured at build time, not read from a checkout at run time) and the
// versions of the libraries it links.
#include <string>
#include <utility>
#include <vector>

namespace rrrt::app {

struct BuildInfo {
  std::string version;   ///< the project's version (CMake's PROJECT_VERSION)
  std::string revision;  ///< git's short hash at build time, "-dirty" with local changes; "unknown" without git
};

const BuildInfo& build_info();

/// (library, version) for every library built in: CGAL, Eigen, the bridges
/// (FCL, Bullet, assimp, OMPL) and FFmpeg. Asking opens the FFmpeg module,
/// so only `--version` asks, not every run.
std::vector<std::pair<std::string, std::string>> linked_libraries();

/// `rrrt --version`'s text: "rrrt VERSION (revision REV)" and a line per library.
std::string version_text();

}  // namespace rrrt::app

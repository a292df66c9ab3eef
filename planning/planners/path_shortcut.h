#pragma once
// Path shortcutting whose every accepted shortcut is certified.
#include "geometry/pose.h"
#include "planning/base/termination.h"
#include "planning/certification/local_planner.h"
#include "planning/space/random.h"

#include <cstddef>
#include <vector>

namespace rrrt::planning {

struct ShortcutStats {
  std::size_t attempts = 0;  ///< shortcuts tried
  std::size_t accepted = 0;  ///< shortcuts certified and applied
};

/// Random shortcutting: `attempts` times, pick waypoints i < j - 1 uniformly
/// (i from rng.uniform_int, then j), and if the straight motion path[i] ->
/// path[j] is certified free (LocalPlanner::certify, conservative
/// advancement), drop the waypoints between them. A certified path stays
/// certified, and its DISP length (sum over waypoints) never grows, by the
/// triangle inequality DISP(a, c) <= DISP(a, b) + DISP(b, c). Stops early
/// when `stop` fires (checked before each attempt with `progress`).
std::vector<geometry::Pose> shortcut_path(std::vector<geometry::Pose> path, LocalPlanner& local, Rng& rng,
                                          std::size_t attempts, ShortcutStats* stats = nullptr,
                                          const Termination* stop = nullptr, const Progress* progress = nullptr);

}  // namespace rrrt::planning

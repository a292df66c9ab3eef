#pragma once
// Small helpers the TreePlanner's source files share: the run's clock and
// exact pose equality.
#include "geometry/pose.h"

#include <chrono>

namespace rrrt::planning::tree_planner_helpers {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Bit for bit the same pose (how a vertex is recognised as the goal or as
/// the other tree's).
inline bool same_pose(const geometry::Pose& a, const geometry::Pose& b) {
  return a.translation == b.translation && a.rotation.coeffs() == b.rotation.coeffs();
}

}  // namespace rrrt::planning::tree_planner_helpers

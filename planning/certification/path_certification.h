#pragma once
// Certifying a whole path, segment by segment (MotionCertifier's windowed
// clearance queries):
// the check every returned path passes, for paths from anywhere (OMPL,
// OMPL.app's .path files, hand-written ones).
#include "geometry/collision_backend.h"
#include "geometry/pose.h"
#include "planning/base/planner_result.h"
#include "planning/base/termination.h"
#include "planning/certification/local_planner.h"
#include "planning/space/se3_space.h"

#include <cstddef>
#include <string>
#include <vector>

namespace rrrt::planning {

/// The verdict on a path.
struct PathCertification {
  bool certified = false;    ///< every segment certified free (false for a path of fewer than 2 poses)
  std::size_t segments = 0;  ///< path.size() - 1
  std::size_t certified_segments = 0;
  std::size_t colliding_segments = 0;    ///< certification proved a collision on them
  std::size_t uncertified_segments = 0;  ///< certification could not decide
  /// The first segment that is not certified (path[k] -> path[k + 1]), its
  /// certification (outcome, parameter s, reason) and the pose at that s
  /// (interpolate(path[k], path[k + 1], s), ready for `rrrt check --pose`);
  /// meaningful only when !certified and segments > 0.
  std::size_t first_failure = 0;
  Certification failure;
  geometry::Pose failure_pose;

  /// "certified", "collides at segment k, s = ..." or "not certified: REASON"
  /// (k counted from 0, as `rrrt check` prints segments).
  std::string verdict() const;
};

/// Certifies `path` in `space` with `certifier`'s clearance queries
/// (LocalPlanner::certify on every segment, with the planners' automatic
/// certification settings: certify_min_clearance = 1e-7 x the robot's hull
/// radius, the default step limit). `stop` (may be null) interrupts it (the
/// rest is "not certified"); with `first_only` it stops at the first segment
/// that is not certified. Queries are counted into `stats` (distance and
/// collision counts and times, certified / refuted / uncertified segments).
/// The certifier must have an exact clearance query (the "cgal" backend), or
/// every segment is "not certified".
PathCertification certify_path(const Se3Space& space, const geometry::CollisionBackend& certifier,
                               const std::vector<geometry::Pose>& path, const Termination* stop,
                               PlannerStatistics& stats, bool first_only = false);

}  // namespace rrrt::planning

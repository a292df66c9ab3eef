#pragma once
// A planner's view of a collision backend: every query counted and timed
// into the run's statistics ("counters live where the work happens").
#include "geometry/collision_backend.h"
#include "planning/base/planner_result.h"

namespace rrrt::planning {

/// Forwards queries to a CollisionBackend and adds their count and wall time
/// to a PlannerStatistics. One per planner run (not thread safe); the backend
/// itself may be shared by many.
class MeteredBackend {
 public:
  MeteredBackend(const geometry::CollisionBackend& backend, PlannerStatistics& stats)
      : backend_(&backend), stats_(&stats) {}

  const geometry::CollisionBackend& backend() const { return *backend_; }
  geometry::Capabilities capabilities() const { return backend_->capabilities(); }

  /// First-hit collision with containment. An undecided answer counts as a
  /// collision (never as free). The pairs that collided in this run's last
  /// queries are tested first: a run's queries come in runs of nearby poses.
  bool in_collision(const geometry::Pose& pose);
  void collide(const geometry::Pose& pose, const geometry::CollisionRequest& request,
               geometry::CollisionResult& result);
  /// Throws std::logic_error when the backend has no distance query.
  void distance(const geometry::Pose& pose, const geometry::DistanceRequest& request, geometry::DistanceResult& result);
  /// Throws std::logic_error when the backend has no contact query.
  void contacts(const geometry::Pose& pose, const geometry::ContactRequest& request, geometry::ContactResult& result);

 private:
  const geometry::CollisionBackend* backend_;
  PlannerStatistics* stats_;
  geometry::CollisionHint recent_hits_;
};

}  // namespace rrrt::planning

#pragma once
// What a planner plans in (shared, immutable) and what it is asked.
#include "geometry/collision_backend.h"
#include "geometry/pose.h"
#include "planning/space/se3_space.h"

#include <memory>

namespace rrrt::planning {

/// The space and the backends, built once per problem and shared by any
/// number of planners (all const; backends are thread safe).
struct PlanningContext {
  std::shared_ptr<const Se3Space> space;
  /// Answers the search's validity queries (and contact queries for RRRT).
  std::shared_ptr<const geometry::CollisionBackend> backend;
  /// Answers certification's distance queries. Null: `backend` itself. When
  /// the search runs on an approximate backend (FCL), set this to the exact
  /// one, so returned paths are still certified exactly.
  std::shared_ptr<const geometry::CollisionBackend> certifier;

  const geometry::CollisionBackend& certifying_backend() const { return certifier ? *certifier : *backend; }
};

/// A start-goal query (world frame poses of the robot's body frame).
struct PlanningQuery {
  geometry::Pose start;
  geometry::Pose goal;
};

}  // namespace rrrt::planning

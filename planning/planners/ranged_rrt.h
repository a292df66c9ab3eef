#pragma once
// Basic RRT with OMPL's step rule, for open scenes.
#include "planning/planners/standard_extension.h"
#include "planning/planners/tree_planner.h"

namespace rrrt::planning {

/// Basic RRT set up as OMPL's RRT is on OMPL.app's problems, for open
/// scenes: steps of at most `range` (default 4% of the position bounds'
/// largest extent) under a metric in which turning weighs little
/// (`rotation_weight` 0.02: DISP of the robot shrunk to 2%, near OMPL's
/// SE(3) distance, where a half turn weighs 1.6 against translations of the
/// scene's size), all or nothing (`extend_stop` reached), with the discrete
/// check's `resolution` at 2% of that extent (DISP; OMPL's 1% of its SE(3)
/// extent checks turns more coarsely still; certification is exact
/// anyway). Where the passage needs the right turn at the right place
/// (alpha-1.5) this explores the turns at each place that a DISP-bounded
/// step would not reach. Name
/// "ranged-rrt"; the default planner races it (docs/planners.md).
class RangedRrt : public TreePlanner {
 public:
  RangedRrt(std::shared_ptr<const PlanningContext> context, PlanningQuery query, std::uint64_t seed);
};

}  // namespace rrrt::planning

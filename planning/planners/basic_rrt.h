#pragma once
// Basic RRT: the paper's baseline planner.
#include "planning/planners/standard_extension.h"
#include "planning/planners/tree_planner.h"

namespace rrrt::planning {

/// The paper's "basic RRT": TreePlanner with the StandardExtension (extend to
/// q_r if the motion is free, else to q_c). Name "rrt".
class BasicRrt : public TreePlanner {
 public:
  BasicRrt(std::shared_ptr<const PlanningContext> context, PlanningQuery query, std::uint64_t seed)
      : TreePlanner("rrt", std::move(context), query, std::make_unique<StandardExtension>(), seed) {}
};

}  // namespace rrrt::planning

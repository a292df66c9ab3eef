#pragma once
// RRRT: the retraction-based RRT of Zhang and Manocha (ICRA 2008).
#include "planning/planners/retraction_extension.h"
#include "planning/planners/tree_planner.h"

namespace rrrt::planning {

/// RRRT (L. Zhang and D. Manocha, "An Efficient Retraction-based RRT
/// Planner", ICRA 2008, doi:10.1109/ROBOT.2008.4543782): TreePlanner with
/// the RetractionExtension (Alg. 1 with Optimize and vertex enhancement).
/// Name "rrrt".
class Rrrt : public TreePlanner {
 public:
  Rrrt(std::shared_ptr<const PlanningContext> context, PlanningQuery query, std::uint64_t seed)
      : TreePlanner("rrrt", std::move(context), query, std::make_unique<RetractionExtension>(), seed) {}
};

}  // namespace rrrt::planning

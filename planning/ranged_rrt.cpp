#include "planning/basic_rrt.h"

#include <cstdio>

namespace rrrt::planning {

RangedRrt::RangedRrt(std::shared_ptr<const PlanningContext> context, PlanningQuery query, std::uint64_t seed)
    : TreePlanner("ranged-rrt", std::move(context), query, std::make_unique<StandardExtension>(ExtendStop::Reached),
                  seed) {
  char range[32];
  std::snprintf(range, sizeof range, "%.6g", 0.04 * this->context().space->max_extent());
  parameters_.set_default("range", range);
  parameters_.set_default("rotation_weight", "0.02");
}

}  // namespace rrrt::planning

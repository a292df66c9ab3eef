#include "planning/planners/ranged_rrt.h"

#include <cstdio>

namespace rrrt::planning {

RangedRrt::RangedRrt(std::shared_ptr<const PlanningContext> context, PlanningQuery query, std::uint64_t seed)
    : TreePlanner("ranged-rrt", std::move(context), query, std::make_unique<StandardExtension>(ExtendStop::Reached),
                  seed) {
  const double extent = this->context().space->max_extent();
  auto set = [&](const char* name, double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", fraction * extent);
    parameters_.set_default(name, text);
  };
  set("range", 0.04);
  set("resolution", 0.02);
  parameters_.set_default("rotation_weight", "0.02");
}

}  // namespace rrrt::planning

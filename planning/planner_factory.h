#pragma once
// Planners by name, for the CLI and the benchmark runner.
#include "planning/base/planner.h"
#include "planning/base/planning_context.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rrrt::planning {

/// One entry of the planner list.
struct PlannerInfo {
  std::string name;     ///< as given to --planner
  std::string summary;  ///< one line
};

/// Every planner make_planner() knows, in a stable order.
std::vector<PlannerInfo> planner_list();

/// Builds the planner `name` for the context and query with `seed`. Throws
/// InputError naming the unknown name and the known ones. The planner's
/// parameters keep their defaults until the caller sets them.
std::unique_ptr<Planner> make_planner(const std::string& name, std::shared_ptr<const PlanningContext> context,
                                      const PlanningQuery& query, std::uint64_t seed);

}  // namespace rrrt::planning

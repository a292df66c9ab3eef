#include "planning/planner_factory.h"

#include "geometry/input_error.h"
#include "planning/planners/basic_rrt.h"
#include "planning/planners/portfolio_planner.h"
#include "planning/planners/ranged_rrt.h"
#include "planning/planners/rrrt_planner.h"

namespace rrrt::planning {

// Add a planner: one entry here and one branch in make_planner (an explicit
// list: self-registration from a static library is dropped by the linker).
std::vector<PlannerInfo> planner_list() {
  return {
      {"portfolio",
       "the default: birrrt raced on two threads against ranged-rrt, then rrrt (once ranged-rrt has used 8M work "
       "units); the least work to a certified path wins"},
      {"rrt", "basic RRT: standard extension to the sample or to the contact configuration q_c"},
      {"ranged-rrt", "basic RRT as OMPL's: steps of 4% of the bounds, turning weighing little, all or nothing"},
      {"rrrt", "retraction-based RRT (Zhang & Manocha 2008): Alg. 1, Optimize, vertex enhancement"},
      {"birrt", "bidirectional basic RRT: start and goal trees, standard extension, connect step"},
      {"birrrt", "bidirectional RRRT: start and goal trees, retraction-based extension and connect step"},
  };
}

std::unique_ptr<Planner> make_planner(const std::string& name, std::shared_ptr<const PlanningContext> context,
                                      const PlanningQuery& query, std::uint64_t seed) {
  if (name == "portfolio") return std::make_unique<PortfolioPlanner>(std::move(context), query, seed);
  if (name == "rrt") return std::make_unique<BasicRrt>(std::move(context), query, seed);
  if (name == "ranged-rrt") return std::make_unique<RangedRrt>(std::move(context), query, seed);
  if (name == "rrrt") return std::make_unique<Rrrt>(std::move(context), query, seed);
  if (name == "birrt")
    return std::make_unique<TreePlanner>("birrt", std::move(context), query, std::make_unique<StandardExtension>(),
                                         seed, TreeMode::Bidirectional);
  if (name == "birrrt")
    return std::make_unique<TreePlanner>("birrrt", std::move(context), query, std::make_unique<RetractionExtension>(),
                                         seed, TreeMode::Bidirectional);
  std::string known;
  for (const auto& p : planner_list()) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError("unknown planner '" + name + "' (known: " + known + ")");
}

}  // namespace rrrt::planning

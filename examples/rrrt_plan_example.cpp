// rrrt as a library, without OMPL: read a problem file, build the exact
// backend and the DISP metric, plan with RRRT, print the certified result.
//
//   rrrt_plan_example PROBLEM.cfg [SECONDS]
//
// Exit 0 solved (every path segment certified), 1 not solved in time,
// 2 bad input.
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "geometry/disp.h"
#include "geometry/input_error.h"
#include "planning/base/planner.h"
#include "planning/base/planning_context.h"
#include "planning/planner_factory.h"
#include "planning/space/se3_space.h"

#include <iostream>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  using namespace rrrt;
  try {
    if (argc < 2 || argc > 3) throw InputError("usage: rrrt_plan_example PROBLEM.cfg [SECONDS]");
    const double seconds = argc == 3 ? std::stod(argv[2]) : 10.0;
    const datasets::Problem problem = datasets::read_problem(argv[1]);
    const geometry::Scene scene = datasets::load_scene(problem);

    auto context = std::make_shared<planning::PlanningContext>();
    auto metric = std::make_shared<const geometry::DispMetric>(scene.robot);
    context->space = std::make_shared<const planning::Se3Space>(problem.bounds, metric);
    context->backend = geometry::make_collision_backend("cgal", scene);  // exact

    const std::uint64_t seed = 1;  // same seed, same tree and path
    auto planner = planning::make_planner("rrrt", context, {problem.start, problem.goal}, seed);
    planner->setup();
    const planning::PlannerStatus status = planner->solve(planning::Termination::time_limit(seconds));
    const planning::PlannerResult& r = planner->result();
    std::cout << r.planner << " on " << problem.name << ": " << planning::to_string(status) << " in "
              << r.stats.total_time << " s, " << r.stats.tree_size << " nodes, " << r.path.size() << " waypoints"
              << (r.path_certified ? " (certified)" : "") << "\n";
    return planning::solved(status) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "rrrt_plan_example: " << e.what() << "\n";
    return 2;
  }
}

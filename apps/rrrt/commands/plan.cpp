// rrrt plan PROBLEM.cfg: plans a path with one of rrrt's planners, certifies
// it, and writes the path, the tree and the run's statistics.
#include "common/figure_options.h"
#include "common/plan_run.h"
#include "rrrt/command.h"

#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/atomic_file.h"
#include "geometry/input_error.h"
#include "planning/ompl/ompl_bridge.h"
#include "planning/planner_factory.h"
#include "render/tree_file.h"

#include <unistd.h>

#include <chrono>
#include <iostream>
#include <sstream>

namespace rrrt::app {
namespace {

using planning::PlannerResult;
using planning::PlannerStatus;
using planning::Termination;

void list_parameters(const planning::Planner& planner, std::ostream& out) {
  out << "parameters of planner '" << planner.name() << "' (set with --param NAME=VALUE,...):\n";
  for (const auto& p : planner.parameters().specs()) {
    std::string range;
    switch (p.type) {
      case planning::ParameterType::Real:
      case planning::ParameterType::Integer:
        range = "[" + planning::format_number(p.min) + ", " + planning::format_number(p.max) + "]";
        break;
      case planning::ParameterType::Bool: range = "true|false"; break;
      case planning::ParameterType::Choice:
        for (const auto& c : p.choices) range += (range.empty() ? "" : "|") + c;
        break;
    }
    out << "  " << p.name << " = " << p.default_text;
    if (!p.unit.empty()) out << " (" << p.unit << ")";
    out << " in " << range << "\n      " << p.help;
    if (p.allows_auto) out << "; auto: " << p.auto_rule;
    out << "\n";
  }
}

// --param NAME=V,NAME=V,... in order.
void parse_params(const std::string& list, std::vector<std::pair<std::string, std::string>>& out) {
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) {
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos || eq == 0) throw InputError("--param: '" + item + "' is not NAME=VALUE");
      out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

// Output locations and figure options fail before any planning.
void check_outputs(const Args& args) {
  for (const char* option : {"--path-out", "--tree-out", "--stats-json"})
    if (args.has(option)) check_output_file(args.text(option, ""), option);
  if (args.has("--render")) {
    check_png_output(args.text("--render", ""), "--render");
    check_figure_options(args);
  }
}

/// The limits and planner parameters of the command line, into `request`.
void read_limits_and_params(const Args& args, PlanRequest& request) {
  if (args.has("--time-limit")) {
    request.time_limit = args.number("--time-limit", 0);
    if (!(*request.time_limit > 0))
      throw InputError("--time-limit: " + args.text("--time-limit", "") + " is not a positive number of seconds");
  }
  if (args.has("--memory-limit")) {
    request.memory_limit_mb = args.number("--memory-limit", 0);
    if (!(*request.memory_limit_mb > 0))
      throw InputError("--memory-limit: " + args.text("--memory-limit", "") + " is not a positive number of MB");
  }
  // An iteration budget makes a run independent of the machine's speed (the
  // time limit does not), so the same seed gives the same tree bit for bit.
  if (args.has("--max-iterations"))
    request.max_iterations = static_cast<std::uint64_t>(args.integer("--max-iterations", 0, 1, (1LL << 62)));
  const std::pair<const char*, const char*> shorthands[] = {
      {"--goal-bias", "goal_bias"}, {"--range", "range"}, {"--resolution", "resolution"}};
  for (const auto& [option, name] : shorthands)
    if (args.has(option)) request.params.emplace_back(name, args.text(option, ""));
  if (args.has("--param")) parse_params(args.text("--param", ""), request.params);
}

/// Solves, with a progress line on a terminal unless `quiet`: a condition
/// that watches and never fires.
PlannerStatus solve_with_progress(PlanRun& run, const std::string& planner, bool quiet) {
  const bool progress_line = !quiet && isatty(2);
  auto last_print = std::chrono::steady_clock::now();
  const Termination watch = Termination::watch(
      [&](const planning::Progress& p) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_print > std::chrono::milliseconds(500)) {
          last_print = now;
          std::cerr << "\r" << planner << ": " << p.iterations << " iterations, " << p.tree_size << " nodes   "
                    << std::flush;
        }
        return false;
      },
      "progress line");
  const PlannerStatus status = run.solve(progress_line ? &watch : nullptr);
  if (progress_line) std::cerr << "\r" << std::string(60, ' ') << "\r" << std::flush;
  return status;
}

/// --path-out, --tree-out, --stats-json and --render, as asked.
void write_outputs(const Args& args, const datasets::Problem& problem, const geometry::Scene& scene,
                   const PlanRun& run) {
  const PlannerResult& result = run.result();
  if (args.has("--path-out") && !result.path.empty()) datasets::write_path(result.path, args.text("--path-out", ""));
  if (args.has("--tree-out")) {
    try {
      render::write_tree_file(tree_drawing(result), args.text("--tree-out", ""));
    } catch (const std::invalid_argument& e) {
      throw std::logic_error(std::string("tree export: ") + e.what());
    }
  }
  if (args.has("--stats-json")) write_file_atomically(args.text("--stats-json", ""), run.stats_json(), "statistics");
  if (args.has("--render")) {
    render::PlanningFigureData figure;
    figure.start = problem.start;
    figure.goal = problem.goal;
    figure.path = result.path;
    figure.tree = tree_drawing(result);
    write_figure(args, problem, scene, figure, args.text("--render", ""));
  }
}

int run_plan(const Args& args) {
  const std::string cfg = args.single_positional("PROBLEM.cfg");
  const bool quiet = args.has("--quiet");
  PlanRequest request;
  request.planner = args.text("--planner", "portfolio");
  request.seed = static_cast<std::uint64_t>(args.integer("--seed", 1, 0, (1LL << 62)));
  request.backend = args.text("--backend", "cgal");

  check_outputs(args);
  const datasets::Problem problem = datasets::read_problem(cfg);
  const geometry::Scene scene = datasets::load_scene(problem);
  read_limits_and_params(args, request);

  PlanRun run(problem, scene, request);
  if (args.has("--list-params")) {
    list_parameters(run.planner(), std::cout);
    return 0;
  }
  const PlannerStatus status = solve_with_progress(run, request.planner, quiet);
  write_outputs(args, problem, scene, run);
  const PlannerResult& result = run.result();
  std::cout << run.summary() << "\n";
  if (!planning::solved(status) && !result.message.empty()) std::cout << "  " << result.message << "\n";
  return planning::solved(status) ? 0 : 1;
}

std::string planner_help() {
  std::string names;
  for (const auto& p : planning::planner_list()) names += (names.empty() ? "" : ", ") + p.name;
  std::string ompl;
  for (const auto& n : ompl_bridge::planner_names()) ompl += (ompl.empty() ? "" : ", ") + n;
  return "planner: " + names + " (default portfolio), ompl:NAME with NAME one of " + ompl +
         " (OMPL's planner on rrrt's checker, path certified), or omplapp:NAME (the OMPL.app baseline: FCL checker, "
         "OMPL's discrete motion check, the cfg's [planner] options and sampler=; solved as OMPL says, the path "
         "certified after the clock; NAME may also be a [planner] instance's .name; NAME@T runs T instances under "
         "OMPL's "
         "ParallelPlan, the first solution stopping the others)";
}

std::vector<OptionSpec> plan_options();

const CommandRegistrar reg({
    "plan",
    "plan a certified path for a problem (exit 0 solved, 1 not solved in time, 2 bad input)",
    "PROBLEM.cfg [options]",
    plan_options(),
    run_plan,
});

std::vector<OptionSpec> plan_options() {
  std::vector<OptionSpec> specs = {
      {"--planner", 1, "NAME", planner_help()},
      {"--seed", 1, "N", "random seed (default 1); same seed, same tree"},
      {"--time-limit", 1, "S", "seconds (default: the cfg's [benchmark] time_limit, else 60)"},
      {"--memory-limit", 1, "MB", "stop when the planner's data exceed this (default: none)"},
      {"--max-iterations", 1, "N",
       "stop after N iterations of the planner's loop (default: none); with a time limit "
       "that does not fire, runs are reproducible bit for bit"},
      {"--path-out", 1, "FILE", "write the path (x y z qx qy qz qw per line) when there is one"},
      {"--tree-out", 1, "FILE", "write the tree (render/tree_file.h format)"},
      {"--stats-json", 1, "FILE", "write the run's statistics and settings as JSON"},
      {"--backend", 1, "NAME",
       "search backend: cgal (exact, default), fcl or bullet (omplapp:NAME always checks with fcl, as "
       "OMPL.app); certification is always exact"},
      {"--goal-bias", 1, "P", "probability of sampling the goal (default 0.05)"},
      {"--range", 1, "R", "longest extension, DISP (default inf: the paper's standard extension)"},
      {"--resolution", 1, "R", "discrete check step, DISP (default: 1% of the bounds' largest extent)"},
      {"--param", 1, "NAME=V,...", "set any planner parameter (see --list-params)"},
      {"--list-params", 0, "", "print the planner's parameters with units, defaults and ranges"},
      {"--render", 1, "IMAGE.png", "draw the problem, the path and the tree (figure options as in rrrt render)"},
      quiet_option(),
  };
  for (auto& spec : figure_option_specs()) specs.push_back(std::move(spec));
  return specs;
}

}  // namespace
}  // namespace rrrt::app

// rrrt plan PROBLEM.cfg: plans a path with one of rrrt's planners, certifies
// it, and writes the path, the tree and the run's statistics.
#include "rrrt/command.h"
#include "rrrt/figure_options.h"

#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "geometry/disp.h"
#include "geometry/atomic_file.h"
#include "geometry/input_error.h"
#include "planning/ompl/ompl_bridge.h"
#include "planning/ompl/ompl_planner.h"
#include "planning/ompl/omplapp_setup.h"
#include "planning/planner_factory.h"
#include "planning/planning_context.h"
#include "render/tree_file.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace rrrt::app {
namespace {

using planning::PlannerResult;
using planning::PlannerStatus;
using planning::Termination;
using planning::VertexTag;

constexpr double kDefaultTimeLimit = 60.0;  // seconds, when the cfg has no [benchmark] time_limit

struct LoadedProblem {
  datasets::Problem problem;
  geometry::Scene scene;
};

LoadedProblem load_problem(const std::string& cfg) {
  LoadedProblem out;
  out.problem = datasets::read_problem(cfg);
  out.scene = datasets::load_scene(out.problem);
  return out;
}

std::string num(double x, int digits = 6) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}


// The tree file's integer tags (render/tree_drawing.h): roots and reached
// samples (start, goal included) are free samples.
int tree_tag(VertexTag tag) {
  switch (tag) {
    case VertexTag::Start:
    case VertexTag::FreeSample:
    case VertexTag::Goal: return render::kTagFreeSample;
    case VertexTag::Contact: return render::kTagContact;
    case VertexTag::Retracted: return render::kTagRetracted;
    case VertexTag::Enhancement: return render::kTagEnhancement;
  }
  return render::kTagFreeSample;
}

render::TreeDrawing tree_drawing(const PlannerResult& r) {
  render::TreeDrawing d;
  d.nodes.reserve(r.tree.size());
  for (const auto& v : r.tree) {
    render::TreeDrawing::Node n;
    n.pose = v.pose;
    n.parent = static_cast<int>(v.parent);
    n.tag = tree_tag(v.tag);
    n.time = v.time;
    d.nodes.push_back(n);
  }
  return d;
}

nlohmann::ordered_json stats_json(const PlannerResult& r, const std::string& problem, const std::string& backend,
                          const std::string& certifier, double time_limit) {
  const auto& s = r.stats;
  nlohmann::ordered_json j;
  j["problem"] = problem;
  j["planner"] = r.planner;
  j["seed"] = r.seed;
  j["status"] = planning::to_string(r.status);
  j["solved"] = planning::solved(r.status);
  j["certified"] = r.path_certified;
  j["path_check"] = r.path_check;
  j["baseline"] = false;
  j["stop_reason"] = planning::to_string(r.stop_reason);
  j["message"] = r.message;
  j["backend"] = backend;
  j["certifier"] = certifier;
  j["time_limit"] = time_limit;
  j["time"] = s.total_time;
  j["iterations"] = s.iterations;
  j["tree_size"] = s.tree_size;
  j["path_length"] = s.path_length;
  j["path_waypoints"] = r.path.size();
  j["collision_queries"] = s.collision_count;
  j["collision_time"] = s.collision_time;
  j["contact_queries"] = s.contact_count;
  j["contact_time"] = s.contact_time;
  j["distance_queries"] = s.distance_count;
  j["distance_time"] = s.distance_time;
  j["clearance_queries"] = s.clearance_count;
  j["clearance_time"] = s.clearance_time;
  j["linking_count"] = s.linking_count;
  j["linking_time"] = s.linking_time;
  j["retraction_count"] = s.retraction_count;
  j["retraction_time"] = s.retraction_time;
  j["nearest_queries"] = s.nearest_count;
  j["collision_tests"] = s.collision_tests;
  j["proximity_tests"] = s.proximity_tests;
  j["work"] = planning::search_work(s, s.tree_size);
  j["nearest_time"] = s.nearest_time;
  j["certification_time"] = s.certification_time;
  j["certified_segments"] = s.certified_segments;
  j["refuted_segments"] = s.refuted_segments;
  j["uncertified_segments"] = s.uncertified_segments;
  j["shortcut_time"] = s.shortcut_time;
  j["shortcuts_accepted"] = s.shortcuts_accepted;
  j["memory_bytes"] = s.memory_bytes;
  nlohmann::ordered_json settings = nlohmann::ordered_json::object();
  for (const auto& setting : r.settings) settings[setting.name] = setting.value;
  j["settings"] = settings;
  nlohmann::ordered_json units = nlohmann::ordered_json::object();
  for (const auto& setting : r.settings)
    if (!setting.note.empty()) units[setting.name] = setting.note;
  j["settings_notes"] = units;
  return j;
}

std::string summary_line(const PlannerResult& r, const std::string& problem) {
  const auto& s = r.stats;
  std::ostringstream o;
  o << r.planner << " on " << problem << " (seed " << r.seed << "): ";
  if (planning::solved(r.status))
    o << "solved in " << num(s.total_time, 4) << " s";
  else
    o << "not solved (" << planning::to_string(r.status) << ") after " << num(s.total_time, 4) << " s";
  o << ", " << s.tree_size << " nodes, " << s.collision_count << " collision queries";
  if (!r.path.empty())
    o << ", path length " << num(s.path_length, 6) << " (DISP, " << r.path.size() << " waypoints, "
      << (r.path_certified ? "certified" : "NOT certified") << ")";
  // The baseline's time is OMPL's search; the verdict came after the clock.
  if (ompl_bridge::is_omplapp_planner_name(r.planner) && !r.path_check.empty())
    o << "; certified after the clock: " << r.path_check;
  return o.str();
}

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

void apply_params(planning::Planner& planner, const std::string& list) {
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) {
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("--param: '" + item + "' is not NAME=VALUE");
      planner.parameters().set(item.substr(0, eq), item.substr(eq + 1));
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

int run_plan(const Args& args) {
  const std::string cfg = args.single_positional("PROBLEM.cfg");
  const bool quiet = args.has("--quiet");
  const std::string planner_name = args.text("--planner", "portfolio");
  const auto seed = static_cast<std::uint64_t>(args.integer("--seed", 1, 0, (1LL << 62)));
  const bool baseline = ompl_bridge::is_omplapp_planner_name(planner_name);
  // The baseline checks states as OMPL.app does, with FCL, whatever --backend
  // says (bench passes one to every run); it certifies exactly afterwards.
  const std::string backend_name = baseline ? "fcl" : args.text("--backend", "cgal");

  // Output locations fail before any planning.
  for (const char* option : {"--path-out", "--tree-out", "--stats-json"})
    if (args.has(option)) check_output_file(args.text(option, ""), option);
  if (args.has("--render")) {
    // Bad figure options fail before any planning.
    check_png_output(args.text("--render", ""), "--render");
    check_figure_options(args);
  }
  LoadedProblem loaded = load_problem(cfg);
  const datasets::Problem& problem = loaded.problem;
  double time_limit = problem.time_limit.value_or(kDefaultTimeLimit);
  if (args.has("--time-limit")) {
    time_limit = args.number("--time-limit", time_limit);
    if (!(time_limit > 0))
      throw InputError("--time-limit: " + args.text("--time-limit", "") + " is not a positive number of seconds");
  }
  std::optional<double> memory_mb;
  if (args.has("--memory-limit")) {
    memory_mb = args.number("--memory-limit", 0);
    if (!(*memory_mb > 0))
      throw InputError("--memory-limit: " + args.text("--memory-limit", "") + " is not a positive number of MB");
  }
  // An iteration budget makes a run independent of the machine's speed (the
  // time limit does not), so the same seed gives the same tree bit for bit.
  std::optional<std::uint64_t> max_iterations;
  if (args.has("--max-iterations"))
    max_iterations = static_cast<std::uint64_t>(args.integer("--max-iterations", 0, 1, (1LL << 62)));

  auto context = std::make_shared<planning::PlanningContext>();
  auto metric = std::make_shared<const geometry::DispMetric>(loaded.scene.robot);
  try {
    context->space = std::make_shared<const planning::Se3Space>(problem.bounds, metric);
  } catch (const InputError& e) {
    throw InputError(e.what(), cfg);  // e.g. degenerate bounds: a fault of the problem file
  }
  context->backend = std::shared_ptr<const geometry::CollisionBackend>(
      geometry::make_collision_backend(backend_name, loaded.scene));
  // Certification always uses the exact backend.
  std::string certifier_name = backend_name;
  if (!context->backend->capabilities().exact) {
    context->certifier = std::shared_ptr<const geometry::CollisionBackend>(
        geometry::make_collision_backend("cgal", loaded.scene));
    certifier_name = "cgal";
  }

  const planning::PlanningQuery query{problem.start, problem.goal};
  std::optional<ompl_bridge::OmplAppPlannerSetup> omplapp_setup;
  std::unique_ptr<planning::Planner> planner;
  if (baseline) {
    const ompl_bridge::BaselineName name = ompl_bridge::parse_baseline_name(planner_name.substr(8));
    omplapp_setup = ompl_bridge::omplapp_planner_setup(problem, name.planner);
    planner = ompl_bridge::OmplPlanner::baseline(*omplapp_setup, context, query, seed, name.threads);
  } else if (ompl_bridge::is_ompl_planner_name(planner_name)) {
    planner = std::make_unique<ompl_bridge::OmplPlanner>(planner_name.substr(5), context, query, seed);
  } else {
    planner = planning::make_planner(planner_name, context, query, seed);
  }
  if (args.has("--list-params")) {
    list_parameters(*planner, std::cout);
    return 0;
  }
  if (args.has("--goal-bias")) planner->parameters().set("goal_bias", args.text("--goal-bias", ""));
  if (args.has("--range")) planner->parameters().set("range", args.text("--range", ""));
  if (args.has("--resolution")) planner->parameters().set("resolution", args.text("--resolution", ""));
  if (args.has("--param")) apply_params(*planner, args.text("--param", ""));
  planner->setup();

  // A progress line on a terminal: a condition that watches and never fires.
  const bool progress_line = !quiet && isatty(2);
  auto last_print = std::chrono::steady_clock::now();
  Termination termination = Termination::time_limit(time_limit);
  if (memory_mb) termination = termination || Termination::memory_limit(static_cast<std::size_t>(*memory_mb * 1048576.0));
  if (max_iterations) termination = termination || Termination::iterations(*max_iterations);
  if (progress_line)
    termination = termination || Termination::watch(
                                     [&](const planning::Progress& p) {
                                       const auto now = std::chrono::steady_clock::now();
                                       if (now - last_print > std::chrono::milliseconds(500)) {
                                         last_print = now;
                                         std::cerr << "\r" << planner_name << ": " << p.iterations << " iterations, "
                                                   << p.tree_size << " nodes   " << std::flush;
                                       }
                                       return false;
                                     },
                                     "progress line");
  const PlannerStatus status = planner->solve(termination);
  if (progress_line) std::cerr << "\r" << std::string(60, ' ') << "\r" << std::flush;
  const PlannerResult& result = planner->result();
  if (status == PlannerStatus::InvalidStart || status == PlannerStatus::InvalidGoal)
    throw InputError(result.message, cfg);

  if (args.has("--path-out") && !result.path.empty())
    datasets::write_path(result.path, args.text("--path-out", ""));
  if (args.has("--tree-out")) {
    try {
      render::write_tree_file(tree_drawing(result), args.text("--tree-out", ""));
    } catch (const std::invalid_argument& e) {
      throw std::logic_error(std::string("tree export: ") + e.what());
    }
  }
  if (args.has("--stats-json")) {
    nlohmann::ordered_json j = stats_json(result, problem.name, backend_name, certifier_name, time_limit);
    if (omplapp_setup) {
      j["baseline"] = true;
      j["omplapp"] = {{"setup", omplapp_setup->origin},
                      {"instance_name", omplapp_setup->name},
                      {"planner_params", omplapp_setup->planner_params},
                      {"context", omplapp_setup->context}};
    }
    write_file_atomically(args.text("--stats-json", ""), j.dump(2) + "\n", "statistics");
  }
  if (args.has("--render")) {
    render::PlanningFigureData figure;
    figure.start = problem.start;
    figure.goal = problem.goal;
    figure.path = result.path;
    figure.tree = tree_drawing(result);
    write_figure(args, problem, loaded.scene, figure, args.text("--render", ""));
  }
  std::cout << summary_line(result, problem.name) << "\n";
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
         "certified after the clock; NAME may also be a [planner] instance's .name; NAME@T runs T instances under OMPL's "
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
        {"--max-iterations", 1, "N", "stop after N iterations of the planner's loop (default: none); with a time limit "
                                     "that does not fire, runs are reproducible bit for bit"},
        {"--path-out", 1, "FILE", "write the path (x y z qx qy qz qw per line) when there is one"},
        {"--tree-out", 1, "FILE", "write the tree (render/tree_file.h format)"},
        {"--stats-json", 1, "FILE", "write the run's statistics and settings as JSON"},
        {"--backend", 1, "NAME", "search backend: cgal (exact, default) or fcl (omplapp:NAME always checks with fcl, as "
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

// rrrt validate: approximate backends (FCL, Bullet) against the exact one, on
// a problem's random and near-contact poses or on the degenerate-mesh suite.
#include "rrrt/command.h"
#include "rrrt/commands/validate_report.h"
#include "rrrt/progress.h"

#include "common/backend_validation.h"
#include "datasets/degenerate_suite.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "geometry/input_error.h"

#include <cstdint>
#include <iostream>
#include <memory>

namespace rrrt::app {
namespace {

/// One progress line per stage of validate_backends / validate_suite.
validation::ValidationProgress progress_lines(std::unique_ptr<ProgressLine>& line, bool quiet) {
  return [&line, quiet, stage = std::string()](const std::string& what, std::size_t done, std::size_t total) mutable {
    if (what != stage || !line) {
      line = std::make_unique<ProgressLine>(what, quiet);
      stage = what;
    }
    line->update(done, total);
    if (done >= total) line->finish();
  };
}

/// --backends LIST, or --backend NAME (one backend), or fcl.
std::vector<std::string> backend_names(const Args& args) {
  if (args.has("--backends") && args.has("--backend"))
    throw InputError("--backend and --backends: give one of them (--backend NAME is --backends NAME)");
  if (args.has("--backend")) return validation::approximate_backend_list(args.text("--backend", ""), "--backend");
  return validation::approximate_backend_list(args.text("--backends", "fcl"), "--backends");
}

int run_problem(const Args& args) {
  const std::string cfg = args.single_positional("PROBLEM.cfg");
  const auto samples = static_cast<std::size_t>(args.integer("--samples", 1000, 1, 100000000));
  const auto seed = static_cast<std::uint64_t>(args.integer("--seed", 1, 0, INT64_MAX));
  const std::string csv = args.text("--csv", "");
  const std::string path_out = args.text("--path-out", "");
  const std::string plot = args.text("--plot", "");
  const bool quiet = args.has("--quiet");
  const std::vector<std::string> names = backend_names(args);

  const datasets::Problem problem = datasets::read_problem(cfg);
  const geometry::Scene scene = datasets::load_scene(problem);
  const auto exact = geometry::make_collision_backend("cgal", scene);
  std::vector<std::unique_ptr<geometry::CollisionBackend>> owned;
  std::vector<const geometry::CollisionBackend*> approximate;
  for (const auto& name : names) {
    owned.push_back(geometry::make_collision_backend(name, scene));
    approximate.push_back(owned.back().get());
  }
  std::size_t obstacle_triangles = 0;
  for (const auto& o : scene.obstacles) obstacle_triangles += o.num_triangles();

  std::unique_ptr<ProgressLine> line;
  validation::ValidationOptions options;
  options.exact_clearances = !plot.empty();
  const validation::BackendValidation v = validation::validate_backends(
      *exact, approximate, problem.bounds, problem.start, samples, seed, progress_lines(line, quiet), options);

  std::ostream& out = std::cout;
  std::string listed;
  for (const auto& n : names) listed += (listed.empty() ? "" : ", ") + n;
  out << "validate " << problem.name << ": robot " << scene.robot.num_triangles() << " triangles, obstacles "
      << obstacle_triangles << " triangles; seed " << seed << "\n";
  out << "exact = " << exact->name() << " (reference), approximate = " << listed << "\n\n";
  if (names.size() == 1)
    validate_report::print_single(out, v, exact->name());
  else
    validate_report::print_several(out, v, exact->name());
  if (!csv.empty()) validate_report::write_disagreements_csv(out, v, csv);
  if (!path_out.empty()) validate_report::write_disagreements_path(out, v, path_out, cfg);
  if (!plot.empty()) validate_report::write_plot(out, v, plot);
  return 0;
}

int run_suite(const Args& args) {
  const std::string suite = args.text("--suite", "");
  if (suite != "degenerate") throw InputError("--suite: unknown suite '" + suite + "' (expected: degenerate)");
  if (!args.positional().empty()) throw InputError("--suite takes no PROBLEM.cfg");
  if (args.has("--plot")) throw InputError("--plot: a plot is drawn for a problem's poses, not for --suite");
  const std::string csv = args.text("--csv", "");
  const bool quiet = args.has("--quiet");
  const std::vector<std::string> names = backend_names(args);

  const auto cases = datasets::degenerate_suite();
  std::unique_ptr<ProgressLine> line;
  const std::vector<validation::SuiteRow> rows = validation::validate_suite(cases, names, progress_lines(line, quiet));
  const std::size_t exact_ok = validate_report::print_suite(std::cout, rows, names);
  if (!csv.empty()) validate_report::write_suite_csv(std::cout, rows, names, csv);
  // The exact backend disagreeing with the ground truth is a defect: exit 1.
  return exact_ok == rows.size() ? 0 : 1;
}

int run(const Args& args) { return args.has("--suite") ? run_suite(args) : run_problem(args); }

const CommandRegistrar reg({
    "validate",
    "check approximate backends (FCL, Bullet) against the exact one (random and near-contact poses, or the "
    "degenerate suite)",
    "PROBLEM.cfg [--backends LIST] [--samples N] [--seed S] [--csv FILE] [--path-out FILE] [--plot FILE.png] | "
    "--suite degenerate [--backends LIST] [--csv FILE]",
    {
        {"--backends", 1, "LIST",
         "comma-separated approximate backends put to the same poses as the exact one (default fcl; e.g. "
         "fcl,bullet)"},
        {"--backend", 1, "NAME", "one approximate backend (the same as --backends NAME)"},
        {"--samples", 1, "N", "uniform poses, and as many near-contact poses (default 1000)"},
        {"--seed", 1, "S", "random seed (default 1)"},
        {"--csv", 1, "FILE", "write the disagreeing poses with both answers and distances (or the suite table) as CSV"},
        {"--path-out", 1, "FILE",
         "write the disagreeing poses as an OMPL.app .path file (rrrt check --path replays it)"},
        {"--plot", 1, "FILE.png",
         "plot each backend's false answers against the poses' exact clearance (also writes FILE.poses.csv)"},
        {"--suite", 1, "NAME",
         "run a generated suite instead of a problem: degenerate (exit 1 if cgal disagrees with its exact ground "
         "truth)"},
        quiet_option(),
    },
    run,
});

}  // namespace
}  // namespace rrrt::app

// rrrt bench: a matrix of problems x planners x seeds, each run an isolated
// `rrrt plan` child process, written as CSV, JSON, OMPL logs and plots. The
// runs go on this machine's cores or to a Slurm cluster (bench/engine.h).
#include "rrrt/bench/modes.h"
#include "rrrt/command.h"

#include "common/build_info.h"
#include "common/plan_run.h"
#include "datasets/problem_file.h"
#include "geometry/input_error.h"
#include "planning/ompl/ompl_bridge.h"
#include "planning/ompl/ompl_planner.h"
#include "planning/ompl/omplapp_setup.h"
#include "planning/planner_factory.h"

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rrrt::app {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buffer;
}

// Unknown names fail here, before any run (each run would only record an error).
void check_planner_names(const std::vector<std::string>& planners) {
  for (const auto& planner : planners) {
    bool known = false;
    if (ompl_bridge::is_ompl_planner_name(planner)) {
      for (const auto& n : ompl_bridge::planner_names()) known = known || "ompl:" + n == planner;
    } else if (ompl_bridge::is_omplapp_planner_name(planner)) {
      known = true;  // an OMPL name or a cfg instance's .name: checked per problem in grid_plan
    } else {
      for (const auto& p : planning::planner_list()) known = known || p.name == planner;
    }
    if (!known) throw InputError("--planners: unknown planner '" + planner + "' (see rrrt plan --help)");
  }
}

/// What every problem of the grid is run with.
struct GridOptions {
  std::vector<std::string> planners;
  int runs = 0;
  std::uint64_t first_seed = 0;
  std::string backend;
};

/// The grid's cells, problem by problem, planner by planner, seed by seed;
/// reads every problem (and sets up its omplapp: planners) before anything runs.
BenchPlan grid_plan(const Args& args, const GridOptions& grid) {
  const auto& planners = grid.planners;
  BenchPlan plan;
  plan.plan_args = split(args.text("--plan-args", ""), ' ');
  for (const auto& cfg : args.positional()) {
    const datasets::Problem problem = datasets::read_problem(cfg);
    const double limit =
        args.has("--time-limit") ? args.number_in("--time-limit", 0, 1e-3, 1e6) : problem.time_limit.value_or(60.0);
    plan.setup.problems.push_back(problem.name);
    for (const auto& planner : planners)
      if (ompl_bridge::is_omplapp_planner_name(planner))
        ompl_bridge::omplapp_planner_setup(
            omplapp_cfg(problem),
            ompl_bridge::parse_baseline_name(planner.substr(8)).planner);  // throws for an unknown name
    for (const auto& planner : planners)
      for (int k = 0; k < grid.runs; ++k)
        plan.cells.push_back({fs::absolute(cfg).string(), problem.name, planner,
                              grid.first_seed + static_cast<std::uint64_t>(k), limit});
  }
  return plan;
}

void refuse_existing_results(const fs::path& dir) {
  for (const char* existing : {"results.csv", "bench.json"})
    if (fs::exists(dir / existing))
      throw InputError("--out: '" + (dir / existing).string() +
                       "' already holds results (results are never overwritten: choose another folder, or "
                       "rrrt bench --resume to run what is missing)");
}

/// The grid's settings and this machine, as bench.json and the reports show them.
void describe_setup(BenchPlan& plan, const fs::path& dir, std::size_t cells, const EngineChoice& engine,
                    const GridOptions& grid) {
  BenchSetup& setup = plan.setup;
  setup.name = dir.filename().string();
  setup.time_limit = plan.cells.front().time_limit;
  setup.runs = grid.runs;
  setup.first_seed = grid.first_seed;
  setup.jobs = engine.name == "local" ? engine.jobs : static_cast<int>(cells);
  setup.backend = grid.backend;
  setup.planners = grid.planners;
  setup.host = host_name();
  setup.cpu = cpu_model();
  setup.revision = build_info().revision;
  setup.date = now_text();
}

/// Creates the folder, writes the plan and runs or submits its cells.
int write_and_execute(const fs::path& dir, const std::string& out_dir, const BenchPlan& plan,
                      const std::vector<std::size_t>& cells, const EngineChoice& engine, const Args& args) {
  const bool fresh = !fs::exists(dir);
  std::error_code ec;
  fs::create_directories(dir / "runs", ec);
  if (ec) throw InputError("--out: cannot create folder '" + out_dir + "': " + ec.message());
  try {
    write_plan(dir, plan);
    return execute(dir, plan, cells, engine, args);
  } catch (const InputError&) {
    // A refused submission leaves nothing behind that --resume would mistake for a grid.
    if (engine.name == "slurm" && !fs::exists(dir / "slurm" / "jobs.json")) {
      fs::remove(plan_file(dir), ec);
      fs::remove_all(dir / "slurm", ec);
      fs::remove_all(dir / "runs", ec);
      if (fresh) fs::remove(dir, ec);
    }
    throw;
  }
}

int run_bench(const Args& args) {
  const auto& positional = args.positional();
  if (!positional.empty() && positional[0] == "collect") return run_collect(args);
  if (!positional.empty() && positional[0] == "task") return run_task(args);
  const EngineChoice engine = engine_of(args);
  if (args.has("--resume")) return run_resume(args, engine);
  if (args.positional().empty()) throw InputError("missing PROBLEM.cfg (one or more)");
  const std::string out_dir = args.text("--out", "");
  if (out_dir.empty()) throw InputError("--out DIR is required");
  GridOptions grid;
  grid.planners = split(args.text("--planners", "portfolio,rrrt,rrt"), ',');
  if (grid.planners.empty()) throw InputError("--planners: expected a comma-separated list");
  check_planner_names(grid.planners);
  grid.runs = static_cast<int>(args.integer("--runs", 10, 1, 100000));
  grid.first_seed = static_cast<std::uint64_t>(args.integer("--seed", 1, 0, (1LL << 62)));
  grid.backend = args.text("--backend", "cgal");

  BenchPlan plan = grid_plan(args, grid);
  const fs::path dir = fs::absolute(out_dir);
  refuse_existing_results(dir);
  std::vector<std::size_t> cells(plan.cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = i;
  if (engine.name == "slurm") check_slurm(plan, cells, engine.slurm);
  describe_setup(plan, dir, cells.size(), engine, grid);
  return write_and_execute(dir, out_dir, plan, cells, engine, args);
}

const CommandRegistrar registrar({
    "bench",
    "run problems x planners x seeds as isolated runs; CSV, JSON, OMPL logs, plots",
    "PROBLEM.cfg [PROBLEM.cfg ...] --out DIR [options]  |  --resume DIR [options]  |  collect DIR [--wait]",
    {{"--out", 1, "DIR", "output folder (must not hold results already)"},
     {"--planners", 1, "LIST",
      "comma-separated planners (default portfolio,rrrt,rrt; ompl:NAME for OMPL's on rrrt's checker, omplapp:NAME for "
      "the OMPL.app baseline)"},
     {"--runs", 1, "N", "runs (seeds) per problem and planner (default 10)"},
     {"--seed", 1, "S", "first seed; run k uses S+k (default 1)"},
     {"--time-limit", 1, "SECONDS", "per run (default: the cfg's [benchmark] time_limit, else 60)"},
     {"--jobs", 1, "N", "parallel runs, --engine local (default: the number of cores)"},
     {"--backend", 1, "NAME", "collision backend for every run (default cgal)"},
     {"--plan-args", 1, "\"ARGS\"", "extra options passed to every `rrrt plan` run"},
     {"--engine", 1, "NAME", "local (default: runs on this machine) or slurm (one job array, a task per run)"},
     {"--partition", 1, "P", "Slurm partition (default: the cluster's default)"},
     {"--sbatch-arg", 1, "ARG", "extra sbatch option, e.g. --sbatch-arg --account=A (repeatable)", true},
     {"--wait", 0, "", "slurm: follow the job array and collect when it ends (also: collect DIR --wait)"},
     {"--resume", 1, "DIR", "run only the cells of DIR's grid that have no result yet (either engine)"},
     {"--no-plots", 0, "", "do not draw times.png and success.png"},
     quiet_option()},
    run_bench,
});

}  // namespace
}  // namespace rrrt::app

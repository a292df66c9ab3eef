// rrrt bench: a matrix of problems x planners x seeds, each run an isolated
// `rrrt plan` child process, written as CSV, JSON, OMPL logs and plots. The
// runs go on this machine's cores or to a Slurm cluster (bench_engine.h).
#include "rrrt/bench_collect.h"
#include "rrrt/bench_engine.h"
#include "rrrt/bench_plan.h"
#include "rrrt/command.h"
#include "rrrt/subprocess.h"

#include "datasets/problem_file.h"
#include "geometry/input_error.h"
#include "planning/ompl/ompl_bridge.h"
#include "planning/ompl/ompl_planner.h"
#include "planning/planner_factory.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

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

std::string first_line_of(const std::string& command) {
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[512];
    if (fgets(buffer, sizeof(buffer), pipe)) out = buffer;
    pclose(pipe);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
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

// Options that say what the grid is: they come from DIR/bench.json under
// --resume and mean nothing to collect.
const char* const kGridOptions[] = {"--out",        "--planners", "--runs",     "--seed",
                                    "--time-limit", "--backend",  "--plan-args"};

struct EngineChoice {
  std::string name;  ///< "local" or "slurm"
  SlurmOptions slurm;
  int jobs = 1;
  bool wait = false;
};

EngineChoice engine_of(const Args& args) {
  EngineChoice e;
  e.name = args.text("--engine", "local");
  if (e.name != "local" && e.name != "slurm")
    throw InputError("--engine: '" + e.name + "' is not an engine (expected local or slurm)");
  for (const char* option : {"--partition", "--sbatch-arg", "--wait"})
    if (e.name == "local" && args.has(option))
      throw InputError(std::string(option) + ": only with --engine slurm");
  if (e.name == "slurm" && args.has("--jobs"))
    throw InputError("--jobs: only with --engine local (Slurm decides how many runs go at once)");
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  e.jobs = static_cast<int>(args.integer("--jobs", cores, 1, 256));
  e.slurm.partition = args.text("--partition", "");
  e.slurm.sbatch_args = args.raw("--sbatch-arg");
  e.wait = args.has("--wait");
  return e;
}

/// Runs (local) or submits (Slurm) `cells` of the plan in `dir`, and
/// collects when the runs are over. Exit status: 0, or 1 when some cells
/// still have no result after collecting.
int execute(const fs::path& dir, const BenchPlan& plan, const std::vector<std::size_t>& cells,
            const EngineChoice& engine, const Args& args) {
  const bool quiet = args.has("--quiet");
  CollectOptions collecting;
  collecting.plots = !args.has("--no-plots");
  const std::string exe = self_executable();
  if (engine.name == "local") {
    const auto start = std::chrono::steady_clock::now();
    run_local(exe, dir, plan, cells, engine.jobs, quiet);
    collecting.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return collect(dir, collecting) ? 1 : 0;
  }
  const std::string job = submit_slurm(exe, dir, plan, cells, engine.slurm);
  std::cout << "submitted " << cells.size() << " runs as Slurm job array " << job << " (task output in "
            << (dir / "slurm").string() << ")\n";
  if (!engine.wait) {
    std::cout << "when it has ended: rrrt bench collect " << dir.string() << " (or collect --wait follows it)\n";
    return 0;
  }
  wait_slurm(dir, plan, quiet);
  return collect(dir, collecting) ? 1 : 0;
}

/// `rrrt bench collect DIR [--wait]`.
int run_collect(const Args& args) {
  if (args.positional().size() != 2)
    throw InputError("collect: expected one results folder (rrrt bench collect DIR)");
  for (const char* option : kGridOptions)
    if (args.has(option)) throw InputError(std::string(option) + ": not with collect (the grid is in DIR/bench.json)");
  for (const char* option : {"--engine", "--partition", "--sbatch-arg", "--jobs", "--resume"})
    if (args.has(option)) throw InputError(std::string(option) + ": not with collect (it runs nothing)");
  const fs::path dir(args.positional()[1]);
  const BenchPlan plan = read_plan(dir);
  if (args.has("--wait")) wait_slurm(dir, plan, args.has("--quiet"));
  CollectOptions collecting;
  collecting.plots = !args.has("--no-plots");
  return collect(dir, collecting) ? 1 : 0;
}

/// `rrrt bench task DIR INDEX`: one cell, as a Slurm array task runs it.
int run_task(const Args& args) {
  if (args.positional().size() != 3) throw InputError("task: expected a results folder and a cell index");
  const fs::path dir(args.positional()[1]);
  const BenchPlan plan = read_plan(dir);
  const std::string& index = args.positional()[2];
  char* end = nullptr;
  const unsigned long long i = std::strtoull(index.c_str(), &end, 10);
  if (index.empty() || *end != '\0' || i >= plan.cells.size())
    throw InputError("task: cell index '" + index + "' is not in 0.." + std::to_string(plan.cells.size() - 1),
                     plan_file(dir).string());
  run_cell(self_executable(), dir, plan, static_cast<std::size_t>(i));
  return 0;
}

/// `rrrt bench --resume DIR`: the cells of DIR without a result.
int run_resume(const Args& args, const EngineChoice& engine) {
  if (!args.positional().empty())
    throw InputError("--resume: unexpected argument '" + args.positional()[0] +
                     "' (the grid comes from DIR/bench.json: give no problem files)");
  for (const char* option : kGridOptions)
    if (args.has(option)) throw InputError(std::string(option) + ": not with --resume (the grid is in DIR/bench.json)");
  const fs::path dir(args.text("--resume", ""));
  const BenchPlan plan = read_plan(dir);
  const auto cells = cells_without_result(dir, plan);
  // A cell still queued or running would run twice.
  if (!cells.empty() && !slurm_jobs(dir).empty())
    for (const auto& [cell, task] : slurm_task_states(dir))
      if (std::find(cells.begin(), cells.end(), cell) != cells.end() && (task.state == "PENDING" || task.state == "RUNNING" || task.state == "COMPLETING" ||
          task.state == "CONFIGURING" || task.state == "SUSPENDED" || task.state == "REQUEUED"))
        throw InputError("--resume: task " + task.task + " (" + plan.cells[cell].problem + " " +
                         plan.cells[cell].planner + " seed " + std::to_string(plan.cells[cell].seed) + ") is " +
                         task.state + " in Slurm: wait for the array (rrrt bench collect " + dir.string() +
                         " --wait) or scancel it first");
  if (engine.name == "slurm" && !cells.empty()) check_slurm(plan, cells, engine.slurm);
  std::cout << "resume " << dir.string() << ": " << cells.size() << " of " << plan.cells.size()
            << " runs have no result\n";
  if (cells.empty()) return collect(dir, {!args.has("--no-plots"), -1}) ? 1 : 0;
  return execute(dir, plan, cells, engine, args);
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
  const auto planners = split(args.text("--planners", "rrrt,rrt"), ',');
  if (planners.empty()) throw InputError("--planners: expected a comma-separated list");
  // Unknown names fail here, before any run (each run would only record an error).
  for (const auto& planner : planners) {
    bool known = false;
    if (ompl_bridge::is_ompl_planner_name(planner)) {
      for (const auto& n : ompl_bridge::planner_names()) known = known || "ompl:" + n == planner;
    } else {
      for (const auto& p : planning::planner_list()) known = known || p.name == planner;
    }
    if (!known) throw InputError("--planners: unknown planner '" + planner + "' (see rrrt plan --help)");
  }
  const int runs = static_cast<int>(args.integer("--runs", 10, 1, 100000));
  const auto first_seed = static_cast<std::uint64_t>(args.integer("--seed", 1, 0, (1LL << 62)));
  const std::string backend = args.text("--backend", "cgal");

  // Validate every problem before running anything.
  BenchPlan plan;
  plan.plan_args = split(args.text("--plan-args", ""), ' ');
  BenchSetup& setup = plan.setup;
  for (const auto& cfg : args.positional()) {
    const datasets::Problem problem = datasets::read_problem(cfg);
    const double limit = args.has("--time-limit") ? args.number_in("--time-limit", 0, 1e-3, 1e6)
                                                  : problem.time_limit.value_or(60.0);
    setup.problems.push_back(problem.name);
    for (const auto& planner : planners)
      for (int k = 0; k < runs; ++k)
        plan.cells.push_back({fs::absolute(cfg).string(), problem.name, planner,
                              first_seed + static_cast<std::uint64_t>(k), limit});
  }
  const fs::path dir = fs::absolute(out_dir);
  for (const char* existing : {"results.csv", "bench.json"})
    if (fs::exists(dir / existing))
      throw InputError("--out: '" + (dir / existing).string() +
                       "' already holds results (results are never overwritten: choose another folder, or "
                       "rrrt bench --resume to run what is missing)");
  std::vector<std::size_t> cells(plan.cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = i;
  if (engine.name == "slurm") check_slurm(plan, cells, engine.slurm);

  setup.name = dir.filename().string();
  setup.time_limit = plan.cells.front().time_limit;
  setup.runs = runs;
  setup.first_seed = first_seed;
  setup.jobs = engine.name == "local" ? engine.jobs : static_cast<int>(cells.size());
  setup.backend = backend;
  setup.planners = planners;
  setup.host = host_name();
  setup.cpu = cpu_model();
  setup.revision = first_line_of("git -C '" RRRT_SOURCE_DIR "' rev-parse --short HEAD 2>/dev/null");
  setup.date = now_text();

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

const CommandRegistrar registrar({
    "bench",
    "run problems x planners x seeds as isolated runs; CSV, JSON, OMPL logs, plots",
    "PROBLEM.cfg [PROBLEM.cfg ...] --out DIR [options]  |  --resume DIR [options]  |  collect DIR [--wait]",
    {{"--out", 1, "DIR", "output folder (must not hold results already)"},
     {"--planners", 1, "LIST", "comma-separated planners (default rrrt,rrt; ompl:NAME for OMPL's)"},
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

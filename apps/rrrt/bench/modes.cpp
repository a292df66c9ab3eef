#include "rrrt/bench/modes.h"

#include "common/install_layout.h"

#include "rrrt/bench/collect.h"
#include "rrrt/bench/warm_cache.h"
#include "rrrt/subprocess.h"

#include "geometry/input_error.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <thread>

namespace rrrt::app {
namespace fs = std::filesystem;

namespace {

// Options that say what the grid is: they come from DIR/bench.json under
// --resume and mean nothing to collect.
const char* const kGridOptions[] = {"--out",        "--planners", "--runs",     "--seed",
                                    "--time-limit", "--backend",  "--plan-args"};

}  // namespace

EngineChoice engine_of(const Args& args) {
  EngineChoice e;
  e.name = args.text("--engine", "local");
  if (e.name != "local" && e.name != "slurm")
    throw InputError("--engine: '" + e.name + "' is not an engine (expected local or slurm)");
  for (const char* option : {"--partition", "--sbatch-arg", "--wait"})
    if (e.name == "local" && args.has(option)) throw InputError(std::string(option) + ": only with --engine slurm");
  if (e.name == "slurm" && args.has("--jobs"))
    throw InputError("--jobs: only with --engine local (Slurm decides how many runs go at once)");
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  e.jobs = static_cast<int>(args.integer("--jobs", cores, 1, 256));
  e.slurm.partition = args.text("--partition", "");
  e.slurm.sbatch_args = args.raw("--sbatch-arg");
  e.wait = args.has("--wait");
  return e;
}

int execute(const fs::path& dir, const BenchPlan& plan, const std::vector<std::size_t>& cells,
            const EngineChoice& engine, const Args& args) {
  const bool quiet = args.has("--quiet");
  CollectOptions collecting;
  collecting.plots = !args.has("--no-plots");
  const std::string exe = self_executable();
  const double warming = warm_scene_cache(plan, cells, quiet);
  if (warming > 0 && !quiet)
    std::cerr << "rrrt bench: scene cache warmed in " << warming << " s (the runs map the built scenes)\n";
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

int run_collect(const Args& args) {
  if (args.positional().size() != 2) throw InputError("collect: expected one results folder (rrrt bench collect DIR)");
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
      if (std::find(cells.begin(), cells.end(), cell) != cells.end() &&
          (task.state == "PENDING" || task.state == "RUNNING" || task.state == "COMPLETING" ||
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

}  // namespace rrrt::app

#include "rrrt/bench/collect.h"

#include "common/install_layout.h"

#include "rrrt/bench/engine.h"
#include "rrrt/bench/plan.h"
#include "rrrt/bench/report.h"

#include "geometry/atomic_file.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <sstream>

namespace rrrt::app {
namespace {
namespace fs = std::filesystem;

/// The row of a cell whose run wrote none: the status says why (Slurm's
/// word for it, in lower case), the time counts at the limit as for any
/// unsolved run.
BenchRun row_without_result(const BenchCell& cell, const SlurmTaskState* task) {
  BenchRun r;
  r.problem = cell.problem;
  r.planner = cell.planner;
  r.seed = cell.seed;
  r.time = cell.time_limit;
  r.exit_code = -1;
  if (!task) {
    r.status = "missing";
    r.note = "no result: the run did not end (interrupted?)";
    return r;
  }
  if (task->state.empty()) {
    r.status = "missing";
    r.note = "no result, and Slurm has no record of task " + task->task;
    return r;
  }
  if (task->state == "TIMEOUT") {
    r.status = "slurm timeout";
  } else if (task->state == "NODE_FAIL") {
    r.status = "node failure";
  } else if (task->state == "COMPLETED") {
    r.status = "missing";  // the task ended without writing its row
  } else {
    r.status = task->state;
    std::transform(r.status.begin(), r.status.end(), r.status.begin(),
                   [](unsigned char c) { return c == '_' ? ' ' : static_cast<char>(std::tolower(c)); });
  }
  r.note = "no result; Slurm: " + task->state + " (task " + task->task + ", output slurm/" + task->task + ".out)";
  return r;
}

std::string engine_text(const std::vector<SlurmJob>& jobs) {
  if (jobs.empty()) return "local";
  std::string ids;
  for (const auto& j : jobs) ids += (ids.empty() ? "" : " ") + j.id;
  return "slurm (job " + ids + ")";
}

}  // namespace

std::size_t collect(const fs::path& dir, const CollectOptions& options) {
  const BenchPlan plan = read_plan(dir);
  const auto jobs = slurm_jobs(dir);
  const auto missing = cells_without_result(dir, plan);
  const auto states = missing.empty() ? std::map<std::size_t, SlurmTaskState>{} : slurm_task_states(dir);
  std::vector<BenchRun> results;
  std::map<std::string, int> absent;  // status -> count, for the closing line
  double wall_sum = 0;
  for (std::size_t i = 0; i < plan.cells.size(); ++i) {
    if (auto row = read_row(dir, plan.cells[i])) {
      wall_sum += row->wall_time;
      results.push_back(*row);
      continue;
    }
    const auto it = states.find(i);
    results.push_back(row_without_result(plan.cells[i], it == states.end() ? nullptr : &it->second));
    ++absent[results.back().status];
  }
  BenchSetup setup = plan.setup;
  setup.engine = engine_text(jobs);
  setup.total_seconds = options.total_seconds >= 0 ? options.total_seconds : wall_sum;

  auto write = [&](const fs::path& path, auto&& body) {
    std::ostringstream text;
    body(text);
    write_file_atomically(path.string(), text.str(), "benchmark output");
  };
  write(dir / "results.json", [&](std::ostream& o) { write_json(setup, results, o); });
  fs::create_directories(dir / "ompl");
  for (const auto& problem : setup.problems) {
    std::vector<BenchRun> mine;
    for (const auto& r : results)
      if (r.problem == problem) mine.push_back(r);
    write(dir / "ompl" / (problem + ".log"), [&](std::ostream& o) { write_ompl_log(setup, problem, mine, o); });
  }
  const auto rows = summarize(results, setup.time_limit);
  write(dir / "summary.txt", [&](std::ostream& o) { print_summary(rows, o); });
  write(dir / "results.csv", [&](std::ostream& o) { write_csv(setup, results, o); });
  print_summary(rows, std::cout);

  const std::string script = installed_data_file("plot_bench.py");
  if (fs::exists(script) && options.plots) {
    const std::string command = "/usr/bin/python3 '" + script + "' '" + (dir / "results.csv").string() + "' '" +
                                dir.string() + "' > '" + (dir / "plots.log").string() + "' 2>&1";
    if (std::system(command.c_str()) != 0)
      std::cerr << "rrrt bench: warning: plotting failed, see " << (dir / "plots.log").string() << "\n";
  }
  if (!fs::exists(script) && options.plots)
    std::cerr << "rrrt bench: warning: no plots: " << script << " is missing (an incomplete install?)\n";
  if (!missing.empty()) {
    std::string counts;
    for (const auto& a : absent) counts += (counts.empty() ? "" : ", ") + std::to_string(a.second) + " " + a.first;
    const bool queued = absent.count("pending") || absent.count("running");
    std::cout << missing.size() << " of " << plan.cells.size() << " runs have no result (" << counts << "): "
              << (queued ? "rrrt bench collect " + dir.string() + " --wait follows those still in Slurm"
                         : "rrrt bench --resume " + dir.string() + " runs them")
              << "\n";
  }
  std::cout << "wrote " << (dir / "results.csv").string() << ", results.json, summary.txt, ompl/*.log"
            << (fs::exists(dir / "times.png") ? ", times.png, success.png" : "") << "\n";
  return missing.size();
}

}  // namespace rrrt::app

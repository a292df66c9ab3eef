// The Slurm engine: one job array per submission, through the ordinary
// client commands (sbatch, squeue, sacct, scontrol), so it needs nothing
// but a Slurm installation whose controller answers, and a file system the
// nodes share with the submitting machine (the results folder).
#include "rrrt/bench/engine.h"
#include "rrrt/progress.h"
#include "rrrt/subprocess.h"

#include "geometry/atomic_file.h"
#include "geometry/input_error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

namespace rrrt::app {
namespace {
namespace fs = std::filesystem;

// Client commands get this long before we call the controller unreachable
// (sbatch retries a refused connection for about 20 s by itself).
constexpr double kClientSeconds = 60;

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

/// A command's output on one line: its lines joined by "; ", banners of
/// '*' (scontrol's "RESTORE SLURMCTLD" box) left out.
std::string one_line(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    line = trimmed(line);
    if (line.empty() || line.find_first_not_of("* ") == std::string::npos ||
        line.find("RESTORE SLURMCTLD") != std::string::npos)
      continue;
    out += (out.empty() ? "" : "; ") + line;
  }
  return out;
}

std::string client(const std::string& name) {
  const std::string path = find_on_path(name);
  if (path.empty())
    throw InputError("--engine slurm: no '" + name +
                     "' on the PATH (is Slurm installed here, or its module loaded?); nothing submitted");
  return path;
}

/// "0-3,7,9-10" for the cells {0,1,2,3,7,9,10}.
std::string array_ranges(std::vector<std::size_t> cells) {
  std::sort(cells.begin(), cells.end());
  std::string out;
  for (std::size_t i = 0; i < cells.size();) {
    std::size_t j = i;
    while (j + 1 < cells.size() && cells[j + 1] == cells[j] + 1) ++j;
    out += (out.empty() ? "" : ",") + std::to_string(cells[i]) + (j > i ? "-" + std::to_string(cells[j]) : "");
    i = j + 1;
  }
  return out;
}

/// Slurm's memory request (MB) for a run whose plan arguments give the
/// planner a --memory-limit: that limit plus room for the program and its
/// scene (a few hundred MB for the largest scenes); 0 when there is none.
long long memory_request_mb(const std::vector<std::string>& plan_args) {
  for (std::size_t i = 0; i + 1 < plan_args.size(); ++i)
    if (plan_args[i] == "--memory-limit") {
      char* end = nullptr;
      const double mb = std::strtod(plan_args[i + 1].c_str(), &end);
      if (end == plan_args[i + 1].c_str() || !(mb > 0))
        throw InputError("--plan-args: --memory-limit '" + plan_args[i + 1] + "' is not a positive number of MB");
      return static_cast<long long>(std::ceil(mb)) + 512;
    }
  return 0;
}

/// sbatch's options for the array of `cells` (everything but the script).
std::vector<std::string> sbatch_options(const fs::path& dir, const BenchPlan& plan,
                                        const std::vector<std::size_t>& cells, const SlurmOptions& options) {
  double backstop = 0;
  for (std::size_t i : cells) backstop = std::max(backstop, backstop_seconds(plan.cells[i]));
  // The task's wall time: the run's backstop (which records a hung run as
  // "killed", as the local engine does) plus a minute to start and write.
  const long long minutes = static_cast<long long>(std::ceil((backstop + 60) / 60));
  std::vector<std::string> argv = {"--job-name=rrrt-bench-" + plan.setup.name,
                                   "--array=" + array_ranges(cells),
                                   "--time=" + std::to_string(minutes),
                                   "--ntasks=1",
                                   "--cpus-per-task=1",
                                   "--output=" + (dir / "slurm" / "%A_%a.out").string()};
  if (const long long mb = memory_request_mb(plan.plan_args)) argv.push_back("--mem=" + std::to_string(mb));
  if (!options.partition.empty()) argv.push_back("--partition=" + options.partition);
  argv.insert(argv.end(), options.sbatch_args.begin(), options.sbatch_args.end());
  return argv;
}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

fs::path jobs_file(const fs::path& dir) { return dir / "slurm" / "jobs.json"; }

std::vector<std::string> job_ids(const std::vector<SlurmJob>& jobs) {
  std::vector<std::string> ids;
  for (const auto& j : jobs) ids.push_back(j.id);
  return ids;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ",") + s;
  return out;
}

/// "JOB_INDEX|STATE" lines into a map; STATE keeps its first word only
/// (sacct writes "CANCELLED by 0"), and sacct's "JOB_[2-4,7%2]" for the
/// tasks still pending together stands for each of them.
void parse_states(const std::string& text, std::map<std::string, std::string>& out) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto bar = line.find('|');
    if (bar == std::string::npos) continue;
    std::string state = line.substr(bar + 1);
    state = trimmed(state.substr(0, state.find(' ')));
    const std::string id = line.substr(0, bar);
    const auto open = id.find("_[");
    if (open == std::string::npos) {
      out[id] = state;
      continue;
    }
    const std::string job = id.substr(0, open);
    std::istringstream ranges(id.substr(open + 2, id.find_first_of("]%", open) - open - 2));
    for (std::string range; std::getline(ranges, range, ',');) {
      const unsigned long lo = std::strtoul(range.c_str(), nullptr, 10);
      const auto dash = range.find('-');
      const unsigned long hi = dash == std::string::npos ? lo : std::strtoul(range.c_str() + dash + 1, nullptr, 10);
      for (unsigned long k = lo; k <= hi && k - lo < 4000001; ++k) out[job + "_" + std::to_string(k)] = state;
    }
  }
}

}  // namespace

void check_slurm(const BenchPlan& plan, const std::vector<std::size_t>& cells, const SlurmOptions& options) {
  const std::string sbatch = client("sbatch");
  client("squeue");
  const std::string scontrol = client("scontrol");
  // A live controller answers in milliseconds; without a readable
  // slurm.conf scontrol retries for a minute before it gives up.
  constexpr double kPingSeconds = 20;
  const CapturedOutcome ping = run_captured({scontrol, "ping"}, kPingSeconds);
  if (!ping.ok())
    throw InputError(
        "--engine slurm: the Slurm controller does not answer (scontrol ping" +
        (ping.outcome.timed_out ? ", stopped after " + std::to_string(static_cast<int>(kPingSeconds)) + " s" : "") +
        ": " + one_line(ping.output) + "); nothing submitted");
  std::vector<std::string> argv = {sbatch, "--test-only"};
  const auto opts = sbatch_options(fs::temp_directory_path(), plan, cells, options);
  argv.insert(argv.end(), opts.begin(), opts.end());
  argv.push_back("--wrap=true");
  const CapturedOutcome test = run_captured(argv, kClientSeconds);
  // Slurm's default MaxArraySize (1001) allows indices up to 1000.
  const std::size_t highest = *std::max_element(cells.begin(), cells.end());
  const std::string hint = highest < 1000 ? ""
                                          : "; the highest array index here is " + std::to_string(highest) +
                                                ": the cluster's MaxArraySize (scontrol show config) must exceed it";
  if (!test.ok())
    throw InputError("--engine slurm: sbatch refuses the job array (sbatch --test-only: " + one_line(test.output) +
                     hint + "); nothing submitted");
}

std::vector<SlurmJob> slurm_jobs(const fs::path& dir) {
  std::vector<SlurmJob> jobs;
  const fs::path path = jobs_file(dir);
  std::ifstream in(path);
  if (!in) return jobs;
  try {
    for (const auto& j : nlohmann::json::parse(in))
      jobs.push_back({j.at("job").get<std::string>(), j.at("cells").get<std::vector<std::size_t>>()});
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("not a list of Slurm jobs: ") + e.what(), path.string());
  }
  return jobs;
}

std::string submit_slurm(const std::string& exe, const fs::path& dir, const BenchPlan& plan,
                         const std::vector<std::size_t>& cells, const SlurmOptions& options) {
  fs::create_directories(dir / "slurm");
  const fs::path script = dir / "slurm" / "task.sh";
  write_file_atomically(script.string(),
                        "#!/bin/sh\n# One cell of " + plan_file(dir).string() +
                            " per array task: the task id is the cell's index.\nexec " + shell_quoted(exe) +
                            " bench task " + shell_quoted(dir.string()) + " \"$SLURM_ARRAY_TASK_ID\"\n",
                        "Slurm task script");
  fs::permissions(script, fs::perms::owner_exec, fs::perm_options::add);
  std::vector<std::string> argv = {client("sbatch"), "--parsable"};
  const auto opts = sbatch_options(dir, plan, cells, options);
  argv.insert(argv.end(), opts.begin(), opts.end());
  argv.push_back(script.string());
  const CapturedOutcome r = run_captured(argv, kClientSeconds);
  // --parsable prints "ID" or "ID;CLUSTER" on a line of its own; warnings
  // (stderr, in the same capture) may come before it.
  std::string id;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    line = trimmed(line.substr(0, line.find(';')));
    if (!line.empty() && line.find_first_not_of("0123456789") == std::string::npos) id = line;
  }
  if (!r.ok() || id.empty()) throw InputError("--engine slurm: sbatch failed: " + one_line(r.output));
  auto jobs = slurm_jobs(dir);
  jobs.push_back({id, cells});
  nlohmann::json j = nlohmann::json::array();
  for (const auto& job : jobs) j.push_back({{"job", job.id}, {"cells", job.cells}});
  write_file_atomically(jobs_file(dir).string(), j.dump(1) + "\n", "Slurm job list");
  return id;
}

void wait_slurm(const fs::path& dir, const BenchPlan& plan, bool quiet) {
  const auto jobs = slurm_jobs(dir);
  if (jobs.empty()) return;
  const std::string squeue = client("squeue");
  const std::string ids = joined(job_ids(jobs));
  ProgressLine progress("bench (slurm job " + ids + ")", quiet);
  const auto start = std::chrono::steady_clock::now();
  auto since_answer = start;
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const CapturedOutcome q = run_captured({squeue, "-h", "-r", "-j", ids, "-o", "%i|%T"}, kClientSeconds);
    // Once the controller has forgotten a job, squeue calls its id invalid.
    const bool forgotten = q.output.find("Invalid job id") != std::string::npos;
    if (!q.ok() && !forgotten) {
      if (std::chrono::duration<double>(now - since_answer).count() > 5 * kClientSeconds)
        throw InputError("--wait: the Slurm controller stopped answering (squeue: " + one_line(q.output) +
                         "); the jobs go on: rrrt bench collect " + dir.string() + " --wait follows them again");
    } else {
      since_answer = now;
      std::map<std::string, std::string> states;
      parse_states(q.output, states);
      int running = 0, pending = 0;
      for (const auto& s : states) (s.second == "RUNNING" || s.second == "COMPLETING" ? running : pending) += 1;
      if (states.empty()) break;
      const std::size_t done = plan.cells.size() - cells_without_result(dir, plan).size();
      progress.update(done, plan.cells.size(),
                      std::to_string(running) + " running, " + std::to_string(pending) + " pending");
    }
    // Poll often at first (short test grids), then gently (a cluster's controller is shared).
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(1.0 + elapsed / 30, 15.0)));
  }
  progress.finish();
  // A shared file system (NFS) may show a row written on a node only after
  // its attribute cache expires (up to a minute): give the rows of tasks
  // Slurm calls completed that long to appear.
  for (int k = 0; k < 30; ++k) {
    bool late = false;
    for (const auto& [cell, task] : slurm_task_states(dir))
      late = late || (task.state == "COMPLETED" && !read_row(dir, plan.cells[cell]));
    if (!late) break;
    std::this_thread::sleep_for(std::chrono::seconds(2));
  }
}

std::map<std::size_t, SlurmTaskState> slurm_task_states(const fs::path& dir) {
  const auto jobs = slurm_jobs(dir);
  std::map<std::size_t, SlurmTaskState> out;
  if (jobs.empty()) return out;
  std::map<std::string, std::string> states;
  const std::string sacct = find_on_path("sacct");
  const std::string squeue = find_on_path("squeue");
  for (const auto& job : jobs) {
    const CapturedOutcome a =
        sacct.empty() ? CapturedOutcome{}
                      : run_captured({sacct, "-n", "-P", "-X", "-j", job.id, "-o", "JobID,State"}, kClientSeconds);
    if (a.ok()) {
      parse_states(a.output, states);
    } else if (!squeue.empty()) {
      // Accounting off: the controller remembers finished jobs for MinJobAge.
      parse_states(run_captured({squeue, "-h", "-r", "-t", "all", "-j", job.id, "-o", "%i|%T"}, kClientSeconds).output,
                   states);
    }
  }
  for (const auto& job : jobs)  // later submissions (resumes) replace earlier ones
    for (std::size_t cell : job.cells) {
      const std::string task = job.id + "_" + std::to_string(cell);
      const auto it = states.find(task);
      out[cell] = {task, it != states.end() ? it->second : ""};
    }
  return out;
}

}  // namespace rrrt::app

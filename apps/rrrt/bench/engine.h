#pragma once
// The engines that run a benchmark's cells: threads on this machine, or one
// Slurm job array (one array task per cell, the task id being the cell's
// index in the plan). Either way each cell runs `rrrt plan` as an isolated
// child and writes its row file (bench/plan.h); `rrrt bench collect` turns
// the rows into the outputs.
#include "rrrt/bench/plan.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rrrt::app {

/// Runs `cells` (indices into plan.cells) here, `jobs` at a time, with a
/// progress line.
void run_local(const std::string& exe, const std::filesystem::path& dir, const BenchPlan& plan,
               const std::vector<std::size_t>& cells, int jobs, bool quiet);

struct SlurmOptions {
  std::string partition;                 ///< empty: the cluster's default partition
  std::vector<std::string> sbatch_args;  ///< passed to sbatch as they are
};

/// Checks, before anything is written, that sbatch, squeue and scontrol are
/// on the PATH, that the controller answers and that sbatch accepts the
/// array for these cells (`sbatch --test-only`); throws InputError saying
/// which failed.
void check_slurm(const BenchPlan& plan, const std::vector<std::size_t>& cells, const SlurmOptions& options);

/// Submits `cells` as one job array running `exe bench task DIR INDEX`
/// (script DIR/slurm/task.sh, task output DIR/slurm/JOB_INDEX.out), records
/// the job in DIR/slurm/jobs.json and returns its id. Throws InputError when
/// sbatch refuses.
std::string submit_slurm(const std::string& exe, const std::filesystem::path& dir, const BenchPlan& plan,
                         const std::vector<std::size_t>& cells, const SlurmOptions& options);

/// The array jobs submitted for DIR (oldest first), each with its cells.
struct SlurmJob {
  std::string id;
  std::vector<std::size_t> cells;
};
std::vector<SlurmJob> slurm_jobs(const std::filesystem::path& dir);

/// Follows DIR's jobs (squeue) with a progress line until none of their
/// tasks is pending or running.
void wait_slurm(const std::filesystem::path& dir, const BenchPlan& plan, bool quiet);

/// What Slurm says about a cell's latest task ("JOB_INDEX" and a state such
/// as CANCELLED, TIMEOUT, NODE_FAIL, PENDING), from sacct, or from squeue
/// (the controller's memory of recent jobs) where accounting is off. Every
/// cell ever submitted is in the map; cells never submitted are not.
struct SlurmTaskState {
  std::string task;
  std::string state;  ///< "" when Slurm has no record of the task
};
std::map<std::size_t, SlurmTaskState> slurm_task_states(const std::filesystem::path& dir);

}  // namespace rrrt::app

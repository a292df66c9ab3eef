#pragma once
// Running one isolated child process with a wall-clock limit.
#include <string>
#include <vector>

namespace rrrt::app {

struct ProcessOutcome {
  int exit_code = -1;      ///< when the child exited normally
  int signal = 0;          ///< when it was killed by a signal (crash or our kill)
  bool timed_out = false;  ///< we killed it at the wall-clock limit
  double wall_seconds = 0;
  long max_rss_kb = 0;  ///< peak resident memory of the child (getrusage)
};

/// Runs argv[0] with argv (no shell), stdout and stderr redirected to
/// `log_file`, and kills it (SIGKILL) once `wall_limit_seconds` have passed.
/// Never throws for the child's failures: they are in the outcome. Throws
/// std::runtime_error when the child cannot be started.
ProcessOutcome run_process(const std::vector<std::string>& argv, const std::string& log_file,
                           double wall_limit_seconds);

/// run_process with the child's stdout and stderr returned as text (for
/// short commands such as sbatch and squeue).
struct CapturedOutcome {
  ProcessOutcome outcome;
  std::string output;
  bool ok() const { return !outcome.timed_out && outcome.signal == 0 && outcome.exit_code == 0; }
};
CapturedOutcome run_captured(const std::vector<std::string>& argv, double wall_limit_seconds);

/// The program `name` as found on the PATH (absolute), or "" when absent.
std::string find_on_path(const std::string& name);

}  // namespace rrrt::app

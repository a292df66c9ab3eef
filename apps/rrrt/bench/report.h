#pragma once
// One row per benchmark run, and the writers for it (CSV, JSON, OMPL log,
// summary table).
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace rrrt::app {

/// One planning run of `rrrt bench`, as measured by the child `rrrt plan`.
struct BenchRun {
  std::string problem;  ///< problem name (the .cfg's stem)
  std::string planner;  ///< e.g. "rrrt", "rrt", "ompl:RRTConnect"
  std::uint64_t seed = 0;
  std::string status;      ///< the planner's status string, or "crashed" / "killed"; without a
                           ///< result, Slurm's state ("cancelled", ...) or "missing" (bench/collect.h)
  bool solved = false;     ///< exact solution, every segment certified (baseline: OMPL's exact solution)
  bool baseline = false;   ///< an omplapp:NAME run: solved as OMPL says, certified after the clock
  bool certified = false;  ///< the returned path certified
  std::string path_check;  ///< the certification's verdict ("certified", "collides at segment k, s = ...", ...)
  double time = 0;         ///< planning time (s) as reported by the planner
  double wall_time = 0;    ///< child process wall time (s), loading included
  long long nodes = 0;
  long long collision_queries = 0;
  long long contact_queries = 0;
  double retraction_share = 0;  ///< retraction time / total time
  double path_length = 0;       ///< DISP length of the path (0 if none)
  long long max_rss_kb = 0;     ///< peak memory of the run (child process)
  int exit_code = 0;
  std::string note;  ///< error text or crash description
  std::string host;  ///< the machine the run ran on (a cluster node under Slurm)
};

/// What a whole benchmark was run with (written as the header of every output).
struct BenchSetup {
  std::string name;
  double time_limit = 0;
  int runs = 0;
  std::uint64_t first_seed = 0;
  int jobs = 1;
  std::string engine = "local";  ///< "local", or "slurm" with its job ids
  std::string backend;
  std::vector<std::string> problems;
  std::vector<std::string> planners;
  std::string host;
  std::string cpu;
  std::string revision;
  std::string date;
  double total_seconds = 0;
};

void write_csv(const BenchSetup& setup, const std::vector<BenchRun>& runs, std::ostream& out);
void write_json(const BenchSetup& setup, const std::vector<BenchRun>& runs, std::ostream& out);
/// OMPL's benchmark log format, readable by ompl_benchmark_statistics (one
/// experiment per problem: call once per problem with that problem's runs).
void write_ompl_log(const BenchSetup& setup, const std::string& problem, const std::vector<BenchRun>& runs,
                    std::ostream& out);

/// Per (problem, planner): runs, success rate, median/min/max time with
/// unsolved runs counted at the time limit, median nodes.
struct BenchSummaryRow {
  std::string problem;
  std::string planner;
  int runs = 0;
  int solved = 0;
  double median_time = 0;
  double min_time = 0;
  double max_time = 0;
  double median_nodes = 0;
  bool baseline = false;
  int collided = 0;  ///< baseline: solved runs whose path collides when certified
};
std::vector<BenchSummaryRow> summarize(const std::vector<BenchRun>& runs, double time_limit);
void print_summary(const std::vector<BenchSummaryRow>& rows, std::ostream& out);

double median(std::vector<double> values);

}  // namespace rrrt::app

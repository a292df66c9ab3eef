#include "rrrt/bench/plan.h"

#include "rrrt/bench/json.h"
#include "rrrt/subprocess.h"

#include "geometry/atomic_file.h"
#include "geometry/input_error.h"

#include <unistd.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace rrrt::app {
namespace fs = std::filesystem;

std::string cell_stem(const BenchCell& c) { return c.problem + "-" + c.planner + "-" + std::to_string(c.seed); }

fs::path row_file(const fs::path& dir, const BenchCell& cell) { return dir / "runs" / (cell_stem(cell) + ".row"); }

fs::path plan_file(const fs::path& dir) { return dir / "bench.json"; }

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BenchCell, cfg, problem, planner, seed, time_limit)

void write_plan(const fs::path& dir, const BenchPlan& plan) {
  const nlohmann::json j = {{"setup", to_json(plan.setup)}, {"plan_args", plan.plan_args}, {"cells", plan.cells}};
  write_file_atomically(plan_file(dir).string(), j.dump(1) + "\n", "benchmark plan");
}

namespace {

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the file", path.string());
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("not valid JSON: ") + e.what(), path.string());
  }
}

}  // namespace

BenchPlan read_plan(const fs::path& dir) {
  const fs::path path = plan_file(dir);
  if (!fs::exists(path))
    throw InputError("no bench.json: not the results folder of an `rrrt bench` run (expected " + path.string() + ")",
                     dir.string());
  const std::string file = path.string();
  const nlohmann::json j = read_json(path);
  BenchPlan plan;
  try {
    plan.setup = bench_setup_from_json(j.at("setup"), file);
    plan.plan_args = j.at("plan_args").get<std::vector<std::string>>();
    plan.cells = j.at("cells").get<std::vector<BenchCell>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("not a benchmark plan: ") + e.what(), file);
  }
  if (plan.cells.empty()) throw InputError("the plan has no cells", file);
  return plan;
}

double backstop_seconds(const BenchCell& cell) { return 1.5 * cell.time_limit + 60; }

namespace {

/// Reads the child's --stats-json file into `run`.
void read_stats(const std::string& path, BenchRun& run) {
  std::ifstream in(path);
  if (!in) return;
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    run.note = std::string("unreadable stats: ") + e.what();
    return;
  }
  auto num = [&j](const char* key, double fallback) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : fallback;
  };
  if (j.contains("status") && j["status"].is_string()) run.status = j["status"].get<std::string>();
  if (j.contains("solved") && j["solved"].is_boolean()) run.solved = j["solved"].get<bool>();
  run.time = num("time", run.time);
  run.nodes = static_cast<long long>(num("tree_size", 0));
  run.collision_queries = static_cast<long long>(num("collision_queries", 0));
  run.contact_queries = static_cast<long long>(num("contact_queries", 0));
  const double total = num("time", 0);
  run.retraction_share = total > 0 ? num("retraction_time", 0) / total : 0;
  run.path_length = num("path_length", 0);
  if (j.contains("baseline") && j["baseline"].is_boolean()) run.baseline = j["baseline"].get<bool>();
  if (j.contains("certified") && j["certified"].is_boolean()) run.certified = j["certified"].get<bool>();
  if (j.contains("path_check") && j["path_check"].is_string()) run.path_check = j["path_check"].get<std::string>();
}

}  // namespace

BenchRun run_cell(const std::string& exe, const fs::path& dir, const BenchPlan& plan, std::size_t index) {
  const BenchCell& s = plan.cells.at(index);
  const std::string stem = cell_stem(s);
  const std::string base = (dir / "runs" / stem).string();
  // A rerun (--resume) must not read an earlier run's statistics.
  std::error_code ec;
  fs::remove(base + ".json", ec);
  std::vector<std::string> argv = {exe,
                                   "plan",
                                   s.cfg,
                                   "--planner",
                                   s.planner,
                                   "--seed",
                                   std::to_string(s.seed),
                                   "--time-limit",
                                   std::to_string(s.time_limit),
                                   "--backend",
                                   plan.setup.backend,
                                   "--stats-json",
                                   base + ".json",
                                   "--quiet"};
  argv.insert(argv.end(), plan.plan_args.begin(), plan.plan_args.end());
  BenchRun r;
  r.problem = s.problem;
  r.planner = s.planner;
  r.seed = s.seed;
  r.host = host_name();
  const ProcessOutcome o = run_process(argv, base + ".log", backstop_seconds(s));
  r.wall_time = o.wall_seconds;
  r.max_rss_kb = o.max_rss_kb;
  r.exit_code = o.exit_code;
  r.time = s.time_limit;
  read_stats(base + ".json", r);
  if (o.timed_out) {
    r.status = "killed";
    r.solved = false;
    r.note = "killed at the wall-clock backstop";
  } else if (o.signal) {
    r.status = "crashed";
    r.solved = false;
    r.note = "signal " + std::to_string(o.signal);
  } else if (o.exit_code >= 2) {
    r.status = "error";
    r.solved = false;
    // Relative to the results folder, so the row is the same wherever it ran.
    r.note = "exit " + std::to_string(o.exit_code) + ", see runs/" + stem + ".log";
  }
  write_file_atomically(row_file(dir, s).string(), to_json(r).dump(1) + "\n", "benchmark row");
  return r;
}

std::optional<BenchRun> read_row(const fs::path& dir, const BenchCell& cell) {
  const fs::path path = row_file(dir, cell);
  if (!fs::exists(path)) return std::nullopt;
  return bench_run_from_json(read_json(path), path.string());
}

std::vector<std::size_t> cells_without_result(const fs::path& dir, const BenchPlan& plan) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < plan.cells.size(); ++i)
    if (!fs::exists(row_file(dir, plan.cells[i]))) out.push_back(i);
  return out;
}

std::string host_name() {
  char host[256] = "unknown";
  gethostname(host, sizeof(host) - 1);
  return host;
}

}  // namespace rrrt::app

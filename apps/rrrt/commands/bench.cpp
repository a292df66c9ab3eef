// rrrt bench: a matrix of problems x planners x seeds, each run an isolated
// `rrrt plan` child process, written as CSV, JSON, OMPL logs and plots.
#include "rrrt/bench_report.h"
#include "rrrt/command.h"
#include "rrrt/progress.h"
#include "rrrt/subprocess.h"

#include "datasets/problem_file.h"
#include "geometry/atomic_file.h"
#include "geometry/input_error.h"
#include "planning/ompl/ompl_bridge.h"
#include "planning/ompl/ompl_planner.h"
#include "planning/ompl/omplapp_setup.h"
#include "planning/planner_factory.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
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

struct RunSpec {
  std::string cfg;
  std::string problem;
  std::string planner;
  std::uint64_t seed;
  double time_limit;
};

int run_bench(const Args& args) {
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
    } else if (ompl_bridge::is_omplapp_planner_name(planner)) {
      known = true;  // an OMPL name or a cfg instance's .name: checked per problem below
    } else {
      for (const auto& p : planning::planner_list()) known = known || p.name == planner;
    }
    if (!known) throw InputError("--planners: unknown planner '" + planner + "' (see rrrt plan --help)");
  }
  const int runs = static_cast<int>(args.integer("--runs", 10, 1, 100000));
  const auto first_seed = static_cast<std::uint64_t>(args.integer("--seed", 1, 0, (1LL << 62)));
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = static_cast<int>(args.integer("--jobs", cores, 1, 256));
  const std::string backend = args.text("--backend", "cgal");
  const auto plan_args = split(args.text("--plan-args", ""), ' ');
  const bool quiet = args.has("--quiet");

  // Validate every problem before running anything.
  std::vector<RunSpec> specs;
  BenchSetup setup;
  for (const auto& cfg : args.positional()) {
    const datasets::Problem problem = datasets::read_problem(cfg);
    const double limit = args.has("--time-limit") ? args.number_in("--time-limit", 0, 1e-3, 1e6)
                                                  : problem.time_limit.value_or(60.0);
    setup.problems.push_back(problem.name);
    for (const auto& planner : planners)
      if (ompl_bridge::is_omplapp_planner_name(planner))
        ompl_bridge::omplapp_planner_setup(problem, planner.substr(8));  // throws for an unknown name
    for (const auto& planner : planners)
      for (int k = 0; k < runs; ++k)
        specs.push_back({cfg, problem.name, planner, first_seed + static_cast<std::uint64_t>(k), limit});
  }
  const fs::path dir(out_dir);
  if (fs::exists(dir / "results.csv"))
    throw InputError("--out: '" + (dir / "results.csv").string() +
                     "' already holds results (results are never overwritten: choose another folder)");
  std::error_code ec;
  fs::create_directories(dir / "runs", ec);
  if (ec) throw InputError("--out: cannot create folder '" + out_dir + "': " + ec.message());

  char host[256] = "unknown";
  gethostname(host, sizeof(host) - 1);
  setup.name = dir.filename().string();
  setup.time_limit = specs.front().time_limit;
  setup.runs = runs;
  setup.first_seed = first_seed;
  setup.jobs = jobs;
  setup.backend = backend;
  setup.planners = planners;
  setup.host = host;
  setup.cpu = cpu_model();
  setup.revision = first_line_of("git -C '" RRRT_SOURCE_DIR "' rev-parse --short HEAD 2>/dev/null");
  setup.date = now_text();

  const std::string exe = self_executable();
  std::vector<BenchRun> results(specs.size());
  std::atomic<std::size_t> next{0}, done{0}, solved{0};
  std::mutex progress_mutex;
  ProgressLine progress("bench", quiet);
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      const RunSpec& s = specs[i];
      const std::string stem = (dir / "runs" / (s.problem + "-" + s.planner + "-" + std::to_string(s.seed))).string();
      std::vector<std::string> argv = {exe, "plan", s.cfg, "--planner", s.planner, "--seed", std::to_string(s.seed),
                                       "--time-limit", std::to_string(s.time_limit), "--backend", backend,
                                       "--stats-json", stem + ".json", "--quiet"};
      argv.insert(argv.end(), plan_args.begin(), plan_args.end());
      BenchRun& r = results[i];
      r.problem = s.problem;
      r.planner = s.planner;
      r.seed = s.seed;
      const ProcessOutcome o = run_process(argv, stem + ".log", 1.5 * s.time_limit + 60);
      r.wall_time = o.wall_seconds;
      r.max_rss_kb = o.max_rss_kb;
      r.exit_code = o.exit_code;
      r.time = s.time_limit;
      read_stats(stem + ".json", r);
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
        r.note = "exit " + std::to_string(o.exit_code) + ", see " + stem + ".log";
      }
      solved += r.solved ? 1 : 0;
      const std::size_t finished = ++done;
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress.update(finished, specs.size(), std::to_string(solved.load()) + " solved");
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < jobs; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  progress.finish();
  setup.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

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

  const std::string script = RRRT_SOURCE_DIR "/papers/plot_bench.py";
  if (fs::exists(script) && !args.has("--no-plots")) {
    const std::string command = "/usr/bin/python3 '" + script + "' '" + (dir / "results.csv").string() + "' '" +
                                dir.string() + "' > '" + (dir / "plots.log").string() + "' 2>&1";
    if (std::system(command.c_str()) != 0)
      std::cerr << "rrrt bench: warning: plotting failed, see " << (dir / "plots.log").string() << "\n";
  }
  std::cout << "wrote " << (dir / "results.csv").string() << ", results.json, summary.txt, ompl/*.log"
            << (fs::exists(dir / "times.png") ? ", times.png, success.png" : "") << "\n";
  return 0;
}

const CommandRegistrar registrar({
    "bench",
    "run problems x planners x seeds as isolated runs; CSV, JSON, OMPL logs, plots",
    "PROBLEM.cfg [PROBLEM.cfg ...] --out DIR [options]",
    {{"--out", 1, "DIR", "output folder (must not hold results already)"},
     {"--planners", 1, "LIST", "comma-separated planners (default rrrt,rrt; ompl:NAME for OMPL's on rrrt's checker, omplapp:NAME for the OMPL.app baseline)"},
     {"--runs", 1, "N", "runs (seeds) per problem and planner (default 10)"},
     {"--seed", 1, "S", "first seed; run k uses S+k (default 1)"},
     {"--time-limit", 1, "SECONDS", "per run (default: the cfg's [benchmark] time_limit, else 60)"},
     {"--jobs", 1, "N", "parallel runs (default: the number of cores)"},
     {"--backend", 1, "NAME", "collision backend for every run (default cgal)"},
     {"--plan-args", 1, "\"ARGS\"", "extra options passed to every `rrrt plan` run"},
     {"--no-plots", 0, "", "do not draw times.png and success.png"},
     quiet_option()},
    run_bench,
});

}  // namespace
}  // namespace rrrt::app

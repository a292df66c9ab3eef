#include "rrrt/bench/json.h"

#include "geometry/input_error.h"

namespace rrrt::app {

// One list of fields per type serves both directions; the JSON keys are the
// member names.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BenchRun, problem, planner, seed, status, solved, time, wall_time, nodes,
                                   collision_queries, contact_queries, retraction_share, path_length, max_rss_kb,
                                   exit_code, note, baseline, certified, path_check, host)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BenchSetup, name, time_limit, runs, first_seed, jobs, engine, backend, problems,
                                   planners, host, cpu, revision, date, total_seconds)

nlohmann::json to_json(const BenchRun& run) { return run; }
nlohmann::json to_json(const BenchSetup& setup) { return setup; }

namespace {

template <typename T>
T from_json_naming(const nlohmann::json& j, const std::string& file, const char* what) {
  try {
    return j.get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("not ") + what + ": " + e.what(), file);
  }
}

}  // namespace

BenchRun bench_run_from_json(const nlohmann::json& j, const std::string& file) {
  return from_json_naming<BenchRun>(j, file, "a benchmark row");
}

BenchSetup bench_setup_from_json(const nlohmann::json& j, const std::string& file) {
  return from_json_naming<BenchSetup>(j, file, "a benchmark setup");
}

}  // namespace rrrt::app

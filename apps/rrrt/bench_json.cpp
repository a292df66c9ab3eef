#include "rrrt/bench_json.h"

#include "geometry/input_error.h"

namespace rrrt::app {

nlohmann::json to_json(const BenchRun& r) {
  return {{"problem", r.problem},
          {"planner", r.planner},
          {"seed", r.seed},
          {"status", r.status},
          {"solved", r.solved},
          {"time", r.time},
          {"wall_time", r.wall_time},
          {"nodes", r.nodes},
          {"collision_queries", r.collision_queries},
          {"contact_queries", r.contact_queries},
          {"retraction_share", r.retraction_share},
          {"path_length", r.path_length},
          {"max_rss_kb", r.max_rss_kb},
          {"exit_code", r.exit_code},
          {"note", r.note},
          {"host", r.host}};
}

nlohmann::json to_json(const BenchSetup& s) {
  return {{"name", s.name},         {"time_limit", s.time_limit}, {"runs", s.runs},
          {"first_seed", s.first_seed}, {"jobs", s.jobs},       {"engine", s.engine},
          {"backend", s.backend},   {"problems", s.problems},     {"planners", s.planners},
          {"host", s.host},         {"cpu", s.cpu},               {"revision", s.revision},
          {"date", s.date},         {"total_seconds", s.total_seconds}};
}

namespace {

/// Reads j[key] into `out`, with the file named when it is absent or mistyped.
template <typename T>
void get(const nlohmann::json& j, const char* key, T& out, const std::string& file) {
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(std::string("missing field '") + key + "'", file);
  try {
    out = it->get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(std::string("field '") + key + "' has the wrong type (" + it->type_name() + ")", file);
  }
}

}  // namespace

BenchRun bench_run_from_json(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object()) throw InputError("expected a JSON object (one benchmark run)", file);
  BenchRun r;
  get(j, "problem", r.problem, file);
  get(j, "planner", r.planner, file);
  get(j, "seed", r.seed, file);
  get(j, "status", r.status, file);
  get(j, "solved", r.solved, file);
  get(j, "time", r.time, file);
  get(j, "wall_time", r.wall_time, file);
  get(j, "nodes", r.nodes, file);
  get(j, "collision_queries", r.collision_queries, file);
  get(j, "contact_queries", r.contact_queries, file);
  get(j, "retraction_share", r.retraction_share, file);
  get(j, "path_length", r.path_length, file);
  get(j, "max_rss_kb", r.max_rss_kb, file);
  get(j, "exit_code", r.exit_code, file);
  get(j, "note", r.note, file);
  get(j, "host", r.host, file);
  return r;
}

BenchSetup bench_setup_from_json(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object()) throw InputError("expected a JSON object (a benchmark's setup)", file);
  BenchSetup s;
  get(j, "name", s.name, file);
  get(j, "time_limit", s.time_limit, file);
  get(j, "runs", s.runs, file);
  get(j, "first_seed", s.first_seed, file);
  get(j, "jobs", s.jobs, file);
  get(j, "engine", s.engine, file);
  get(j, "backend", s.backend, file);
  get(j, "problems", s.problems, file);
  get(j, "planners", s.planners, file);
  get(j, "host", s.host, file);
  get(j, "cpu", s.cpu, file);
  get(j, "revision", s.revision, file);
  get(j, "date", s.date, file);
  get(j, "total_seconds", s.total_seconds, file);
  return s;
}

}  // namespace rrrt::app

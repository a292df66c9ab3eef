#include "rrrt/bench/report.h"

#include "rrrt/bench/json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace rrrt::app {

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void write_csv(const BenchSetup& setup, const std::vector<BenchRun>& runs, std::ostream& out) {
  out << std::setprecision(9);
  out << "# rrrt bench " << setup.name << ": time limit " << setup.time_limit << " s, backend " << setup.backend
      << ", engine " << setup.engine << ", jobs " << setup.jobs << ", host " << setup.host << ", cpu " << setup.cpu
      << ", revision " << setup.revision << ", date " << setup.date << "\n";
  out << "problem,planner,seed,status,solved,time,wall_time,nodes,collision_queries,contact_queries,"
         "retraction_share,path_length,max_rss_kb,exit_code,note,certified,path_check,host\n";
  for (const auto& r : runs)
    out << csv_field(r.problem) << ',' << csv_field(r.planner) << ',' << r.seed << ',' << csv_field(r.status) << ','
        << (r.solved ? 1 : 0) << ',' << r.time << ',' << r.wall_time << ',' << r.nodes << ',' << r.collision_queries
        << ',' << r.contact_queries << ',' << r.retraction_share << ',' << r.path_length << ',' << r.max_rss_kb << ','
        << r.exit_code << ',' << csv_field(r.note) << ',' << (r.certified ? 1 : 0) << ',' << csv_field(r.path_check)
        << ',' << csv_field(r.host) << "\n";
}

void write_json(const BenchSetup& setup, const std::vector<BenchRun>& runs, std::ostream& out) {
  nlohmann::json j;
  j["setup"] = to_json(setup);
  j["runs"] = nlohmann::json::array();
  for (const auto& r : runs) j["runs"].push_back(to_json(r));
  out << j.dump(2) << "\n";
}

void write_ompl_log(const BenchSetup& setup, const std::string& problem, const std::vector<BenchRun>& runs,
                    std::ostream& out) {
  // The layout ompl::tools::Benchmark::saveResultsToStream writes and
  // ompl_benchmark_statistics parses; names must be single tokens.
  auto token = [](std::string s) {
    std::replace(s.begin(), s.end(), ' ', '_');
    return s;
  };
  out << std::setprecision(9);
  out << "rrrt version 0.1.0\n";
  out << "Experiment " << token(problem) << "\n";
  out << "0 experiment properties\n";
  out << "Running on " << token(setup.host) << "\n";
  out << "Starting at " << setup.date << "\n";
  out << "<<<|\nrrrt bench: backend " << setup.backend << ", engine " << setup.engine << ", jobs " << setup.jobs
      << ", revision " << setup.revision << "\n|>>>\n";
  out << "<<<|\n" << setup.cpu << "\n|>>>\n";
  out << setup.first_seed << " is the random seed\n";
  out << setup.time_limit << " seconds per run\n";
  out << "0 MB per run\n";
  out << setup.runs << " runs per planner\n";
  out << setup.total_seconds << " seconds spent to collect the data\n";
  out << "0 enum types\n";
  std::vector<std::string> planners;
  for (const auto& r : runs)
    if (std::find(planners.begin(), planners.end(), r.planner) == planners.end()) planners.push_back(r.planner);
  out << planners.size() << " planners\n";
  for (const auto& planner : planners) {
    out << token(planner) << "\n0 common properties\n";
    out << "9 properties for each run\n"
           "time REAL\nsolved BOOLEAN\ncorrect_solution BOOLEAN\ngraph_states INTEGER\n"
           "collision_checks INTEGER\ncontact_queries INTEGER\nretraction_share REAL\n"
           "solution_length REAL\nseed INTEGER\n";
    std::vector<const BenchRun*> mine;
    for (const auto& r : runs)
      if (r.planner == planner) mine.push_back(&r);
    out << mine.size() << " runs\n";
    for (const BenchRun* r : mine)
      out << r->time << "; " << (r->solved ? 1 : 0) << "; " << (r->solved && r->certified ? 1 : 0) << "; " << r->nodes
          << "; " << r->collision_queries << "; " << r->contact_queries << "; " << r->retraction_share << "; "
          << (r->solved ? r->path_length : 0.0) << "; " << r->seed << "; \n";
    out << ".\n";
  }
}

std::vector<BenchSummaryRow> summarize(const std::vector<BenchRun>& runs, double time_limit) {
  std::map<std::pair<std::string, std::string>, std::vector<const BenchRun*>> groups;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& r : runs) {
    auto key = std::make_pair(r.problem, r.planner);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  std::vector<BenchSummaryRow> rows;
  for (const auto& key : order) {
    BenchSummaryRow row;
    row.problem = key.first;
    row.planner = key.second;
    std::vector<double> times, nodes;
    for (const BenchRun* r : groups[key]) {
      ++row.runs;
      row.solved += r->solved ? 1 : 0;
      row.baseline = row.baseline || r->baseline;
      row.collided += r->baseline && r->solved && r->path_check.rfind("collides", 0) == 0 ? 1 : 0;
      times.push_back(r->solved ? r->time : std::max(r->time, time_limit));
      nodes.push_back(static_cast<double>(r->nodes));
    }
    row.median_time = median(times);
    row.min_time = *std::min_element(times.begin(), times.end());
    row.max_time = *std::max_element(times.begin(), times.end());
    row.median_nodes = median(nodes);
    rows.push_back(row);
  }
  return rows;
}

void print_summary(const std::vector<BenchSummaryRow>& rows, std::ostream& out) {
  out << std::left << std::setw(16) << "problem" << std::setw(20) << "planner" << std::right << std::setw(9) << "solved"
      << std::setw(12) << "median s" << std::setw(10) << "min s" << std::setw(10) << "max s" << std::setw(13)
      << "median nodes" << std::setw(9) << "collide"
      << "\n";
  for (const auto& r : rows) {
    std::ostringstream solved;
    solved << r.solved << "/" << r.runs;
    out << std::left << std::setw(16) << r.problem << std::setw(20) << r.planner << std::right << std::setw(9)
        << solved.str() << std::fixed << std::setprecision(2) << std::setw(12) << r.median_time << std::setw(10)
        << r.min_time << std::setw(10) << r.max_time << std::setprecision(0) << std::setw(13) << r.median_nodes
        << std::defaultfloat << std::setprecision(6) << std::setw(9)
        << (r.baseline ? std::to_string(r.collided) + "/" + std::to_string(r.solved) : std::string("-")) << "\n";
  }
  out << "(time of unsolved runs counted at the time limit; collide: omplapp:NAME baseline runs solved as OMPL\n"
         " says whose path collides when certified after the clock, of those solved)\n";
}

}  // namespace rrrt::app

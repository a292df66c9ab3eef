#include "planning/ompl/omplapp_setup.h"

#include "geometry/input_error.h"
#include "planning/ompl/ompl_bridge.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace rrrt::ompl_bridge {

namespace {

// OMPL.app's benchmark planner keys and the OMPL planners they allocate
// (those rrrt's bridge builds; OMPL.app also knows lazyrrt and pdst).
const std::vector<std::pair<std::string, std::string>>& key_table() {
  static const std::vector<std::pair<std::string, std::string>> table = {{"rrt", "RRT"},
                                                                         {"rrtconnect", "RRTConnect"},
                                                                         {"kpiece", "KPIECE1"},
                                                                         {"bkpiece", "BKPIECE1"},
                                                                         {"lbkpiece", "LBKPIECE1"},
                                                                         {"est", "EST"},
                                                                         {"sbl", "SBL"},
                                                                         {"prm", "PRM"},
                                                                         {"stride", "STRIDE"}};
  return table;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The [problem] keys OMPL.app's BenchmarkOptions declares; every other
// [problem] key becomes planner context.
bool declared_problem_key(const std::string& key) {
  static const std::set<std::string> keys = {"name", "world", "robot", "threshold", "solution_length"};
  if (keys.count(key)) return true;
  for (const char* prefix : {"start.", "goal.", "volume."})
    if (key.rfind(prefix, 0) == 0) return true;
  return false;
}

// OMPL.app's planner context from [problem]: the keys its BenchmarkOptions
// does not declare, lower-cased as it reads them.
std::map<std::string, std::string> problem_context(const OmplAppCfg& problem) {
  std::map<std::string, std::string> context;
  for (const auto& [key, value] : problem.problem_keys)
    if (!declared_problem_key(lower(key))) context[lower(key)] = value;
  return context;
}

std::string ompl_name_of(const std::string& key) {
  for (const auto& [k, name] : key_table())
    if (k == key) return name;
  return "";
}

}  // namespace

std::string omplapp_key(const std::string& ompl_name) {
  for (const auto& [key, name] : key_table())
    if (name == ompl_name) return key;
  return "";
}

std::vector<OmplAppPlannerSetup> omplapp_planner_instances(const OmplAppCfg& problem) {
  std::vector<OmplAppPlannerSetup> instances;
  std::map<std::string, std::string> pending_context;  // "problem." lines before any instance
  int last = -1;
  const auto latest_of = [&](const std::string& ompl_name) {
    for (int i = static_cast<int>(instances.size()) - 1; i >= 0; --i)
      if (instances[static_cast<std::size_t>(i)].ompl_name == ompl_name) return i;
    return -1;
  };
  const auto add = [&](const std::string& ompl_name, std::size_t entry) {
    OmplAppPlannerSetup s;
    s.ompl_name = ompl_name;
    s.context = pending_context;
    s.file = problem.file;
    s.origin = problem.file + " [planner] entry " + std::to_string(entry + 1);
    pending_context.clear();
    instances.push_back(s);
    return static_cast<int>(instances.size()) - 1;
  };
  for (std::size_t e = 0; e < problem.planner_entries.size(); ++e) {
    const std::string key = lower(problem.planner_entries[e].first);
    const std::string& value = problem.planner_entries[e].second;
    if (key.rfind("problem.", 0) == 0) {
      (last < 0 ? pending_context : instances[static_cast<std::size_t>(last)].context)[key.substr(8)] = value;
      continue;
    }
    const auto dot = key.find('.');
    const std::string ompl_name = ompl_name_of(key.substr(0, dot));
    if (ompl_name.empty()) continue;  // OMPL.app ignores (or cannot build) it
    if (dot == std::string::npos) {
      last = add(ompl_name, e);
      continue;
    }
    last = latest_of(ompl_name);
    if (last < 0) last = add(ompl_name, e);
    const std::string option = key.substr(dot + 1);
    auto& instance = instances[static_cast<std::size_t>(last)];
    if (option == "name")
      instance.name = value;
    else
      instance.planner_params[option] = value;
  }
  // The problem-wide context under each instance's own.
  for (auto& instance : instances) {
    auto merged = problem_context(problem);
    for (const auto& [k, v] : instance.context) merged[k] = v;
    instance.context = merged;
  }
  return instances;
}

OmplAppPlannerSetup omplapp_planner_setup(const OmplAppCfg& problem, const std::string& name) {
  const auto instances = omplapp_planner_instances(problem);
  for (const auto& instance : instances)
    if (!instance.name.empty() && instance.name == name) return instance;
  const auto names = planner_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    for (const auto& instance : instances)
      if (!instance.name.empty()) known += ", " + instance.name;
    throw InputError("unknown planner 'omplapp:" + name +
                     "' (expected an OMPL planner or a [planner] instance's .name: " + known + ")");
  }
  for (const auto& instance : instances)
    if (instance.ompl_name == name) return instance;
  OmplAppPlannerSetup defaults;
  defaults.ompl_name = name;
  defaults.file = problem.file;
  defaults.origin = "OMPL's defaults (" + problem.file + " has no [planner] entry for it)";
  defaults.context = problem_context(problem);
  return defaults;
}

}  // namespace rrrt::ompl_bridge

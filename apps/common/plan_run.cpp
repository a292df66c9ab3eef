#include "common/plan_run.h"

#include "geometry/collision_backend.h"
#include "geometry/disp.h"
#include "geometry/input_error.h"
#include "planning/base/planning_context.h"
#include "planning/ompl/ompl_planner.h"
#include "planning/ompl/omplapp_setup.h"
#include "planning/planner_factory.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

namespace rrrt::app {

using planning::PlannerResult;
using planning::PlannerStatus;
using planning::Termination;
using planning::VertexTag;

namespace {

std::string num(double x, int digits = 6) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

// The tree file's integer tags (render/tree_drawing.h).
int tree_tag(VertexTag tag) {
  switch (tag) {
    case VertexTag::Start:
    case VertexTag::FreeSample:
    case VertexTag::Goal: return render::kTagFreeSample;
    case VertexTag::Contact: return render::kTagContact;
    case VertexTag::Retracted: return render::kTagRetracted;
    case VertexTag::Enhancement: return render::kTagEnhancement;
  }
  return render::kTagFreeSample;
}

}  // namespace

ompl_bridge::OmplAppCfg omplapp_cfg(const datasets::Problem& problem) {
  ompl_bridge::OmplAppCfg cfg;
  cfg.file = problem.file;
  cfg.planner_entries = problem.planner_entries;
  if (const auto it = problem.sections.find("problem"); it != problem.sections.end()) cfg.problem_keys = it->second;
  return cfg;
}

std::shared_ptr<const planning::Se3Space> problem_space(const datasets::Problem& problem,
                                                        const geometry::Scene& scene) {
  try {
    return std::make_shared<const planning::Se3Space>(problem.bounds,
                                                      std::make_shared<const geometry::DispMetric>(scene.robot));
  } catch (const InputError& e) {
    throw InputError(e.what(), problem.file);  // e.g. degenerate bounds: a fault of the problem file
  }
}

planning::PathCertification certify_problem_path(const datasets::Problem& problem, const geometry::Scene& scene,
                                                 const geometry::CollisionBackend& certifier,
                                                 const std::vector<geometry::Pose>& path,
                                                 planning::PlannerStatistics& stats) {
  return planning::certify_path(*problem_space(problem, scene), certifier, path, nullptr, stats, true);
}

PlanRun::PlanRun(const datasets::Problem& problem, const geometry::Scene& scene, const PlanRequest& request)
    : problem_(problem), request_(request) {
  const bool baseline = ompl_bridge::is_omplapp_planner_name(request.planner);
  // The baseline checks states as OMPL.app does, with FCL, whatever the
  // request says; it certifies exactly afterwards.
  backend_name_ = baseline ? "fcl" : request.backend;
  time_limit_ = request.time_limit.value_or(problem.time_limit.value_or(kDefaultTimeLimit));
  if (!(time_limit_ > 0)) throw InputError("time limit " + num(time_limit_) + " is not a positive number of seconds");

  auto context = std::make_shared<planning::PlanningContext>();
  context->space = problem_space(problem, scene);
  context->backend =
      std::shared_ptr<const geometry::CollisionBackend>(geometry::make_collision_backend(backend_name_, scene));
  // Certification always uses the exact backend.
  certifier_name_ = backend_name_;
  if (!context->backend->capabilities().exact) {
    context->certifier =
        std::shared_ptr<const geometry::CollisionBackend>(geometry::make_collision_backend("cgal", scene));
    certifier_name_ = "cgal";
  }
  const planning::PlanningQuery query{problem.start, problem.goal};
  if (baseline) {
    const ompl_bridge::BaselineName name = ompl_bridge::parse_baseline_name(request.planner.substr(8));
    omplapp_setup_ = std::make_unique<ompl_bridge::OmplAppPlannerSetup>(
        ompl_bridge::omplapp_planner_setup(omplapp_cfg(problem), name.planner));
    planner_ = ompl_bridge::OmplPlanner::baseline(*omplapp_setup_, context, query, request.seed, name.threads);
  } else if (ompl_bridge::is_ompl_planner_name(request.planner)) {
    planner_ = std::make_unique<ompl_bridge::OmplPlanner>(request.planner.substr(5), context, query, request.seed);
  } else {
    planner_ = planning::make_planner(request.planner, context, query, request.seed);
  }
  for (const auto& [name, value] : request.params) planner_->parameters().set(name, value);
}

PlanRun::~PlanRun() = default;

PlannerStatus PlanRun::solve(const Termination* extra) {
  planner_->setup();
  Termination termination = Termination::time_limit(time_limit_);
  if (request_.memory_limit_mb)
    termination =
        termination || Termination::memory_limit(static_cast<std::size_t>(*request_.memory_limit_mb * 1048576.0));
  if (request_.max_iterations) termination = termination || Termination::iterations(*request_.max_iterations);
  if (extra) termination = termination || *extra;
  const PlannerStatus status = planner_->solve(termination);
  if (status == PlannerStatus::InvalidStart || status == PlannerStatus::InvalidGoal)
    throw InputError(planner_->result().message, problem_.file);
  return status;
}

std::string PlanRun::stats_json() const {
  const PlannerResult& r = result();
  const auto& s = r.stats;
  nlohmann::ordered_json j;
  j["problem"] = problem_.name;
  j["planner"] = r.planner;
  j["seed"] = r.seed;
  j["status"] = planning::to_string(r.status);
  j["solved"] = planning::solved(r.status);
  j["certified"] = r.path_certified;
  j["path_check"] = r.path_check;
  j["baseline"] = omplapp_setup_ != nullptr;
  j["stop_reason"] = planning::to_string(r.stop_reason);
  j["message"] = r.message;
  j["backend"] = backend_name_;
  j["certifier"] = certifier_name_;
  j["time_limit"] = time_limit_;
  j["time"] = s.total_time;
  j["iterations"] = s.iterations;
  j["tree_size"] = s.tree_size;
  j["path_length"] = s.path_length;
  j["path_waypoints"] = r.path.size();
  j["collision_queries"] = s.collision_count;
  j["collision_time"] = s.collision_time;
  j["contact_queries"] = s.contact_count;
  j["contact_time"] = s.contact_time;
  j["distance_queries"] = s.distance_count;
  j["distance_time"] = s.distance_time;
  j["clearance_queries"] = s.clearance_count;
  j["clearance_time"] = s.clearance_time;
  j["linking_count"] = s.linking_count;
  j["linking_time"] = s.linking_time;
  j["retraction_count"] = s.retraction_count;
  j["retraction_time"] = s.retraction_time;
  j["nearest_queries"] = s.nearest_count;
  j["nearest_bounds"] = s.nearest_bounds;
  j["nearest_distances"] = s.nearest_distances;
  j["collision_tests"] = s.collision_tests;
  j["proximity_tests"] = s.proximity_tests;
  j["work"] = planning::search_work(s);
  j["certification_work"] = s.certification_work;
  j["nearest_time"] = s.nearest_time;
  j["certification_time"] = s.certification_time;
  j["certified_segments"] = s.certified_segments;
  j["background_certified_segments"] = s.background_certified_segments;
  j["background_certification_time"] = s.background_certification_time;
  j["refuted_segments"] = s.refuted_segments;
  j["uncertified_segments"] = s.uncertified_segments;
  j["shortcut_time"] = s.shortcut_time;
  j["shortcuts_accepted"] = s.shortcuts_accepted;
  j["memory_bytes"] = s.memory_bytes;
  nlohmann::ordered_json settings = nlohmann::ordered_json::object();
  for (const auto& setting : r.settings) settings[setting.name] = setting.value;
  j["settings"] = settings;
  nlohmann::ordered_json units = nlohmann::ordered_json::object();
  for (const auto& setting : r.settings)
    if (!setting.note.empty()) units[setting.name] = setting.note;
  j["settings_notes"] = units;
  if (omplapp_setup_) {
    j["omplapp"] = {{"setup", omplapp_setup_->origin},
                    {"instance_name", omplapp_setup_->name},
                    {"planner_params", omplapp_setup_->planner_params},
                    {"context", omplapp_setup_->context}};
  }
  return j.dump(2) + "\n";
}

std::string PlanRun::summary() const {
  const PlannerResult& r = result();
  const auto& s = r.stats;
  std::ostringstream o;
  o << r.planner << " on " << problem_.name << " (seed " << r.seed << "): ";
  if (planning::solved(r.status))
    o << "solved in " << num(s.total_time, 4) << " s";
  else
    o << "not solved (" << planning::to_string(r.status) << ") after " << num(s.total_time, 4) << " s";
  o << ", " << s.tree_size << " nodes, " << s.collision_count << " collision queries";
  if (!r.path.empty())
    o << ", path length " << num(s.path_length, 6) << " (DISP, " << r.path.size() << " waypoints, "
      << (r.path_certified ? "certified" : "NOT certified") << ")";
  // The baseline's time is OMPL's search; the verdict came after the clock.
  if (ompl_bridge::is_omplapp_planner_name(r.planner) && !r.path_check.empty())
    o << "; certified after the clock: " << r.path_check;
  return o.str();
}

render::TreeDrawing tree_drawing(const PlannerResult& r) {
  render::TreeDrawing d;
  d.nodes.reserve(r.tree.size());
  for (const auto& v : r.tree) {
    render::TreeDrawing::Node n;
    n.pose = v.pose;
    n.parent = static_cast<int>(v.parent);
    n.tag = tree_tag(v.tag);
    n.time = v.time;
    d.nodes.push_back(n);
  }
  return d;
}

}  // namespace rrrt::app

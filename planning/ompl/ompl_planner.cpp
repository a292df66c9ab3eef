#include "planning/ompl/ompl_planner.h"

#include "geometry/input_error.h"
#include "planning/certification/path_certification.h"
#include "planning/ompl/ompl_bridge.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/multiplan/ParallelPlan.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>

namespace ob = ompl::base;

namespace rrrt::ompl_bridge {

struct OmplPlanner::Impl {
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  std::vector<ob::PlannerPtr> planners;  // one per thread (ParallelPlan when more than one)
  double elapsed = 0;
};

bool is_ompl_planner_name(const std::string& name) { return name.rfind("ompl:", 0) == 0; }
bool is_omplapp_planner_name(const std::string& name) { return name.rfind("omplapp:", 0) == 0; }

BaselineName parse_baseline_name(const std::string& name) {
  BaselineName out;
  const std::size_t at = name.rfind('@');
  out.planner = name.substr(0, at);
  if (at == std::string::npos) return out;
  const std::string t = name.substr(at + 1);
  std::size_t used = 0;
  long threads = 0;
  try {
    threads = std::stol(t, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != t.size() || threads < 1 || threads > 64)
    throw InputError("planner 'omplapp:" + name + "': '@" + t + "' is not a thread count (expected @1 to @64)");
  out.threads = static_cast<unsigned>(threads);
  return out;
}

std::unique_ptr<OmplPlanner> OmplPlanner::baseline(const OmplAppPlannerSetup& setup,
                                                   std::shared_ptr<const planning::PlanningContext> context,
                                                   planning::PlanningQuery query, std::uint64_t seed,
                                                   unsigned threads) {
  auto planner = std::make_unique<OmplPlanner>(setup.ompl_name, std::move(context), query, seed);
  planner->baseline_ = true;
  planner->threads_ = threads;
  planner->setup_ = setup;
  planner->result_.planner = planner->name();
  // OMPL.app's sampler= becomes the recorded valid_state_sampler setting.
  if (const auto sampler = setup.context.find("sampler"); sampler != setup.context.end()) {
    try {
      planner->parameters().set("valid_state_sampler", sampler->second);
    } catch (const InputError& e) {
      throw InputError("sampler = " + sampler->second + " (OMPL.app's valid state sampler): " + e.what(), setup.file);
    }
    planner->setup_.context.erase("sampler");
  }
  planner->result_.settings = planner->parameters_.snapshot();
  return planner;
}

OmplPlanner::OmplPlanner(std::string ompl_name, std::shared_ptr<const planning::PlanningContext> context,
                         planning::PlanningQuery query, std::uint64_t seed)
    : ompl_name_(std::move(ompl_name)), context_(std::move(context)), query_(query), seed_(seed) {
  parameters_.declare_real("motion_resolution", "fraction of the largest extent",
                           "OMPL's discrete motion check step (OMPL's default 0.01)", 0.01, 1e-6, 1);
  parameters_.declare_choice("valid_state_sampler", "OMPL's valid state sampler", "uniform", sampler_names());
  const auto names = planner_names();
  if (std::find(names.begin(), names.end(), ompl_name_) == names.end())
    make_planner(ompl_name_, nullptr);  // throws the InputError listing the names
  result_.planner = name();
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
}

OmplPlanner::~OmplPlanner() = default;

void OmplPlanner::setup() {
  static bool seeded = false;
  if (!seeded) {
    ompl::RNG::setSeed(seed_ == 0 ? 1 : seed_);  // OMPL rejects 0
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    seeded = true;
  }
  impl_ = std::make_unique<Impl>();
  impl_->si =
      make_space_information(context_->space->bounds(), *context_->backend, parameters_.real("motion_resolution"));
  set_valid_state_sampler(impl_->si, parameters_.choice("valid_state_sampler"));
  if (baseline_ && !setup_.context.empty()) {
    // OMPL.app's CFGBenchmark::preSwitchEvent: the sampler (taken in
    // baseline()) picks the valid state sampler, every other context key
    // goes to the SpaceInformation's parameters (unknown ones ignored).
    bool applied = false;
    try {
      applied = impl_->si->params().setParams(setup_.context, true);
    } catch (const std::exception&) {  // OMPL throws for some unreadable numbers
    }
    if (!applied) {
      std::string keys;
      for (const auto& [key, value] : setup_.context) keys += (keys.empty() ? "" : ", ") + key + " = " + value;
      throw InputError(
          "OMPL's SpaceInformation refuses a value among the planner context " + keys + " (" + setup_.origin + ")",
          setup_.file);
    }
    impl_->si->setup();  // the motion validator's resolution may have changed
  }
  impl_->pdef = std::make_shared<ob::ProblemDefinition>(impl_->si);
  ob::ScopedState<> start(impl_->si->getStateSpace()), goal(impl_->si->getStateSpace());
  to_state(query_.start, start.get());
  to_state(query_.goal, goal.get());
  impl_->pdef->setStartAndGoalStates(start, goal);
  impl_->planners.clear();
  for (unsigned i = 0; i < threads_; ++i) impl_->planners.push_back(make_instance());
  result_ = planning::PlannerResult{};
  result_.planner = name();
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
}

// One OMPL planner instance, with the baseline's name and options.
ob::PlannerPtr OmplPlanner::make_instance() const {
  ob::PlannerPtr planner = make_planner(ompl_name_, impl_->si);
  if (baseline_) {
    // OMPL.app's CFGBenchmark::allocPlanner: the instance's name, then its
    // options through the planner's declared parameters.
    if (!setup_.name.empty()) planner->setName(setup_.name);
    for (const auto& [key, value] : setup_.planner_params) {
      bool applied = planner->params().hasParam(key);
      try {
        applied = applied && planner->params().setParam(key, value);
      } catch (const std::exception&) {  // OMPL throws for some unreadable numbers
        applied = false;
      }
      if (!applied) {
        std::vector<std::string> known;
        planner->params().getParamNames(known);
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        throw InputError("option '" + omplapp_key(ompl_name_) + "." + key + "=" + value + "' (" + setup_.origin +
                         ") is unknown to OMPL's " + ompl_name_ + " or not a valid value (its parameters: " + list +
                         ")");
      }
    }
  }
  planner->setProblemDefinition(impl_->pdef);
  planner->setup();
  return planner;
}

void OmplPlanner::clear() {
  if (impl_) setup();
}

planning::PlannerStatus OmplPlanner::solve(const planning::Termination& termination) {
  using planning::PlannerStatus;
  if (!impl_) setup();
  const auto& space = *context_->space;
  const auto& backend = *context_->backend;
  if (!space.bounds().contains(query_.start.translation) || backend.in_collision(query_.start)) {
    result_.status = PlannerStatus::InvalidStart;
    result_.message = "start is in collision or outside the bounds";
    return result_.status;
  }
  if (!space.bounds().contains(query_.goal.translation) || backend.in_collision(query_.goal)) {
    result_.status = PlannerStatus::InvalidGoal;
    result_.message = "goal is in collision or outside the bounds";
    return result_.status;
  }
  const auto before = backend.counters().collision_queries.load();
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerTerminationCondition ptc([&termination] { return termination(planning::Progress{}); });
  ob::PlannerStatus status;
  if (impl_->planners.size() == 1) {
    status = impl_->planners.front()->solve(ptc);
  } else {
    // OMPL's own multi-threaded planning: the first solution stops the others.
    ompl::tools::ParallelPlan parallel(impl_->pdef);
    for (const auto& planner : impl_->planners) parallel.addPlanner(planner);
    status = parallel.solve(ptc, false);
  }
  impl_->elapsed += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  planning::PlannerStatistics& stats = result_.stats;
  stats.total_time = impl_->elapsed;
  stats.collision_count += backend.counters().collision_queries.load() - before;
  ob::PlannerData data(impl_->si);
  impl_->planners.front()->getPlannerData(data);
  result_.tree.clear();
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    planning::TreeVertex v;
    v.pose = to_pose(data.getVertex(i).getState());
    std::vector<unsigned> incoming;
    data.getIncomingEdges(i, incoming);
    v.parent = incoming.empty() ? -1 : static_cast<std::int64_t>(incoming.front());
    v.tag = incoming.empty() ? planning::VertexTag::Start : planning::VertexTag::FreeSample;
    result_.tree.push_back(v);
  }
  stats.tree_size = result_.tree.size();

  result_.path.clear();
  result_.path_certified = false;
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result_.status =
        status == ob::PlannerStatus::APPROXIMATE_SOLUTION ? PlannerStatus::ApproximateSolution : PlannerStatus::Timeout;
    result_.stop_reason = termination.reason(planning::Progress{});
    result_.message = std::string("OMPL: ") + status.asString();
    return result_.status;
  }
  const auto* path = impl_->pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  for (std::size_t i = 0; i < path->getStateCount(); ++i)
    result_.path.push_back(to_pose(path->getState(static_cast<unsigned>(i))));

  if (baseline_) {
    // OMPL's answer stands; the certification runs after the clock stopped.
    result_.status = PlannerStatus::DiscreteSolution;
    result_.stop_reason = planning::StopReason::Solution;
    certify_result(nullptr);
    result_.message = "OMPL: exact solution; path " + result_.path_check;
    return result_.status;
  }
  certify_result(&termination);
  result_.status = result_.path_certified ? PlannerStatus::CertifiedSolution : PlannerStatus::SolvedNotCertified;
  result_.stop_reason = planning::StopReason::Solution;
  if (result_.path_certified) result_.message = "path found by OMPL and certified";
  return result_.status;
}

// Every segment certified by the exact backend's clearance windows (planning::certify_path); its queries are counted
// apart, so the search's collision count stays the search's.
void OmplPlanner::certify_result(const planning::Termination* stop) {
  const auto& space = *context_->space;
  planning::PlannerStatistics cert_stats;
  const auto c0 = std::chrono::steady_clock::now();
  const planning::PathCertification c =
      planning::certify_path(space, context_->certifying_backend(), result_.path, stop, cert_stats);
  planning::PlannerStatistics& stats = result_.stats;
  stats.certification_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  stats.distance_count += cert_stats.distance_count;
  stats.clearance_count += cert_stats.clearance_count;
  stats.clearance_time += cert_stats.clearance_time;
  stats.collision_count += cert_stats.collision_count;
  stats.collision_time += cert_stats.collision_time;
  stats.certified_segments += cert_stats.certified_segments;
  stats.refuted_segments += cert_stats.refuted_segments;
  stats.uncertified_segments += cert_stats.uncertified_segments;
  stats.path_length = 0;
  for (std::size_t i = 1; i < result_.path.size(); ++i)
    stats.path_length += space.distance(result_.path[i - 1], result_.path[i]);
  result_.path_certified = c.certified;
  result_.path_check = c.verdict();
  if (!c.certified) result_.message = c.verdict();
}

}  // namespace rrrt::ompl_bridge

#include "planning/ompl/ompl_planner.h"

#include "planning/local_planner.h"
#include "planning/metered_backend.h"
#include "planning/ompl/ompl_bridge.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>

namespace ob = ompl::base;

namespace rrrt::ompl_bridge {

struct OmplPlanner::Impl {
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerPtr planner;
  double elapsed = 0;
};

bool is_ompl_planner_name(const std::string& name) { return name.rfind("ompl:", 0) == 0; }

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
  impl_->si = make_space_information(context_->space->bounds(), *context_->backend,
                                     parameters_.real("motion_resolution"));
  set_valid_state_sampler(impl_->si, parameters_.choice("valid_state_sampler"));
  impl_->pdef = std::make_shared<ob::ProblemDefinition>(impl_->si);
  ob::ScopedState<> start(impl_->si->getStateSpace()), goal(impl_->si->getStateSpace());
  to_state(query_.start, start.get());
  to_state(query_.goal, goal.get());
  impl_->pdef->setStartAndGoalStates(start, goal);
  impl_->planner = make_planner(ompl_name_, impl_->si);
  impl_->planner->setProblemDefinition(impl_->pdef);
  impl_->planner->setup();
  result_ = planning::PlannerResult{};
  result_.planner = name();
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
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
  const ob::PlannerStatus status = impl_->planner->solve(ptc);
  impl_->elapsed += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  planning::PlannerStatistics& stats = result_.stats;
  stats.total_time = impl_->elapsed;
  stats.collision_count += backend.counters().collision_queries.load() - before;
  ob::PlannerData data(impl_->si);
  impl_->planner->getPlannerData(data);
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
    result_.status = status == ob::PlannerStatus::APPROXIMATE_SOLUTION ? PlannerStatus::ApproximateSolution
                                                                        : PlannerStatus::Timeout;
    result_.stop_reason = termination.reason(planning::Progress{});
    result_.message = std::string("OMPL: ") + status.asString();
    return result_.status;
  }
  const auto* path = impl_->pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  for (std::size_t i = 0; i < path->getStateCount(); ++i) result_.path.push_back(to_pose(path->getState(static_cast<unsigned>(i))));

  // Certify every segment with the exact backend (conservative advancement).
  planning::PlannerStatistics cert_stats;
  planning::MeteredBackend checker(backend, cert_stats), certifier(context_->certifying_backend(), cert_stats);
  planning::LocalPlannerSettings local;
  local.resolution = parameters_.real("motion_resolution") * space.max_extent();
  local.contact_tolerance = 0.01 * local.resolution;
  const double r = space.metric().radius() > 0 ? space.metric().radius() : space.max_extent();
  local.certify_min_clearance = 1e-7 * r;
  planning::LocalPlanner lp(space, checker, certifier, local, cert_stats);
  const auto c0 = std::chrono::steady_clock::now();
  bool all = true;
  stats.path_length = 0;
  for (std::size_t i = 1; i < result_.path.size(); ++i) {
    stats.path_length += space.distance(result_.path[i - 1], result_.path[i]);
    const auto c = lp.certify(result_.path[i - 1], result_.path[i], &termination);
    if (c.outcome == planning::CertificationOutcome::Certified) {
      ++stats.certified_segments;
    } else {
      all = false;
      ++(c.outcome == planning::CertificationOutcome::Collision ? stats.refuted_segments : stats.uncertified_segments);
      result_.message = "segment " + std::to_string(i) + " not certified: " + c.reason;
    }
  }
  stats.certification_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  stats.distance_count += cert_stats.distance_count;
  stats.clearance_count += cert_stats.clearance_count;
  stats.clearance_time += cert_stats.clearance_time;
  result_.path_certified = all;
  result_.status = all ? PlannerStatus::ExactSolution : PlannerStatus::SolvedNotCertified;
  result_.stop_reason = planning::StopReason::Solution;
  if (all) result_.message = "path found by OMPL and certified";
  return result_.status;
}

}  // namespace rrrt::ompl_bridge

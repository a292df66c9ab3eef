#include "planning/ompl/rrrt_as_ompl_planner.h"

#include "geometry/disp.h"
#include "geometry/input_error.h"
#include "planning/ompl/ompl_bridge.h"
#include "planning/planner_factory.h"
#include "planning/space/se3_space.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <climits>
#include <exception>

namespace ob = ompl::base;

namespace rrrt::ompl_bridge {
namespace {

// OMPL's names: "RRRT", "BiRRRT", "RRRTPortfolio"; the baselines get a
// prefix so that "rrt" does not pass for OMPL's own RRT in a benchmark log.
std::string ompl_name(const std::string& planner) {
  if (planner == "rrrt") return "RRRT";
  if (planner == "portfolio") return "RRRTPortfolio";
  if (planner == "birrrt") return "BiRRRT";
  return "rrrt_" + planner;
}

bool same_pose(const geometry::Pose& a, const geometry::Pose& b) {
  return a.translation == b.translation && a.rotation.coeffs() == b.rotation.coeffs();
}

// OMPL's range hint: discrete values "a,b" or "low:step:high" (integers).
std::string range_suggestion(const planning::ParameterSpec& spec) {
  switch (spec.type) {
    case planning::ParameterType::Bool: return "false,true";
    case planning::ParameterType::Choice: {
      std::string out;
      for (const auto& c : spec.choices) out += (out.empty() ? "" : ",") + c;
      return out;
    }
    case planning::ParameterType::Integer:
      return planning::format_number(spec.min) + ":1:" + planning::format_number(spec.max);
    case planning::ParameterType::Real: return "";
  }
  return "";
}

ob::PlannerStatus to_ompl(planning::PlannerStatus status) {
  switch (status) {
    case planning::PlannerStatus::InvalidStart: return ob::PlannerStatus::INVALID_START;
    case planning::PlannerStatus::InvalidGoal: return ob::PlannerStatus::INVALID_GOAL;
    case planning::PlannerStatus::CertifiedSolution:
    case planning::PlannerStatus::DiscreteSolution: return ob::PlannerStatus::EXACT_SOLUTION;
    case planning::PlannerStatus::MemoryLimit: return ob::PlannerStatus::ABORT;
    // No certified path: OMPL gets no path at all (never an uncertified one).
    case planning::PlannerStatus::Timeout:
    case planning::PlannerStatus::ApproximateSolution:
    case planning::PlannerStatus::SolvedNotCertified: return ob::PlannerStatus::TIMEOUT;
  }
  return ob::PlannerStatus::UNKNOWN;
}

}  // namespace

geometry::Bounds3 se3_bounds(const ob::SpaceInformation& si) {
  const auto* space = dynamic_cast<const ob::SE3StateSpace*>(si.getStateSpace().get());
  if (space == nullptr)
    throw InputError("RRRT plans on SE(3): the SpaceInformation's state space '" + si.getStateSpace()->getName() +
                     "' is not an ompl::base::SE3StateSpace");
  const ob::RealVectorBounds& b = space->getBounds();
  geometry::Bounds3 bounds;
  for (int k = 0; k < 3; ++k) {
    bounds.min[k] = b.low[static_cast<std::size_t>(k)];
    bounds.max[k] = b.high[static_cast<std::size_t>(k)];
  }
  return bounds;
}

std::shared_ptr<const planning::PlanningContext> make_planning_context(const geometry::Bounds3& bounds,
                                                                       const geometry::Scene& scene,
                                                                       const std::string& backend) {
  auto context = std::make_shared<planning::PlanningContext>();
  auto metric = std::make_shared<const geometry::DispMetric>(scene.robot);
  context->space = std::make_shared<const planning::Se3Space>(bounds, metric);
  context->backend = geometry::make_collision_backend(backend, scene);
  if (!context->backend->capabilities().exact) context->certifier = geometry::make_collision_backend("cgal", scene);
  return context;
}

RrrtAsOmplPlanner::RrrtAsOmplPlanner(const ob::SpaceInformationPtr& si,
                                     std::shared_ptr<const planning::PlanningContext> context,
                                     const std::string& planner)
    : ob::Planner(si, ompl_name(planner)), planner_(planner), context_(std::move(context)) {
  if (!context_ || !context_->space || !context_->backend)
    throw InputError("RrrtAsOmplPlanner: the PlanningContext needs a space (for its DISP metric) and a backend");
  se3_bounds(*si);  // throws for a space that is not SE(3)
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.approximateSolutions = false;
  // The rrrt planner declares its parameters in its constructor: build one
  // to read them (no search is run; the query is never looked at).
  settings_ = planning::make_planner(planner_, context_, planning::PlanningQuery{}, 1)->parameters();
  declare_ompl_parameters();
  // Named as the final statistics in getPlannerData(), which overwrite
  // them there (OMPL copies progress properties into PlannerData; a name
  // like Benchmark's own "solved BOOLEAN" would overwrite its run column).
  addPlannerProgressProperty("rrrt iterations INTEGER", [this] { return std::to_string(progress_iterations_.load()); });
  addPlannerProgressProperty("rrrt tree size INTEGER", [this] { return std::to_string(progress_tree_size_.load()); });
}

RrrtAsOmplPlanner::RrrtAsOmplPlanner(const ob::SpaceInformationPtr& si, const geometry::Scene& scene,
                                     const std::string& backend, const std::string& planner)
    : RrrtAsOmplPlanner(si, make_planning_context(se3_bounds(*si), scene, backend), planner) {}

RrrtAsOmplPlanner::~RrrtAsOmplPlanner() { free_tree_states(); }

void RrrtAsOmplPlanner::declare_ompl_parameters() {
  for (const auto& spec : settings_.specs()) {
    const std::string name = spec.name;
    params_.declareParam<std::string>(
        name, [this, name](std::string value) { set_setting(name, value); },
        [this, name] { return settings_.text(name); });
    params_[name].setRangeSuggestion(range_suggestion(spec));
  }
  params_.declareParam<std::string>(
      "seed",
      [this](std::string value) {
        planning::ParameterSet p;
        p.declare_integer("seed", "", "0: from OMPL's RNG", 0, 0, 1LL << 53);
        p.set("seed", value);  // throws InputError for a bad value
        seed_ = static_cast<std::uint64_t>(p.integer("seed"));
        search_.reset();
        free_tree_states();
      },
      [this] { return std::to_string(seed_); });
}

void RrrtAsOmplPlanner::set_setting(const std::string& name, const std::string& value) {
  settings_.set(name, value);  // throws InputError for a bad value
  search_.reset();             // the next solve() starts over with the new value
  free_tree_states();
}

void RrrtAsOmplPlanner::setup() {
  ob::Planner::setup();
  // The SI's bounds are the space; the model (backends, metric) is ours.
  auto context = std::make_shared<planning::PlanningContext>(*context_);
  context->space = std::make_shared<const planning::Se3Space>(se3_bounds(*si_), context_->space->metric_ptr());
  context_ = std::move(context);
  search_.reset();
  free_tree_states();
}

void RrrtAsOmplPlanner::clear() {
  ob::Planner::clear();
  search_.reset();
  free_tree_states();
  progress_iterations_ = 0;
  progress_tree_size_ = 0;
}

const planning::PlannerResult& RrrtAsOmplPlanner::rrrtResult() const {
  return search_ ? search_->result() : empty_result_;
}

ob::PlannerStatus RrrtAsOmplPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();  // OMPL's convention: a missing problem definition throws
  if (pdef_->getStartStateCount() == 0) {
    OMPL_ERROR("%s: no start state", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  if (pdef_->getStartStateCount() > 1)
    OMPL_WARN("%s: %u start states; only the first is used", getName().c_str(), pdef_->getStartStateCount());
  planning::PlanningQuery query;
  query.start = to_pose(pdef_->getStartState(0));
  const ob::Goal* goal = pdef_->getGoal().get();
  if (const auto* state_goal = dynamic_cast<const ob::GoalState*>(goal)) {
    query.goal = to_pose(state_goal->getState());
  } else if (const auto* region = dynamic_cast<const ob::GoalSampleableRegion*>(goal);
             region != nullptr && region->canSample()) {
    if (search_ && same_pose(query.start, query_.start)) {
      query.goal = query_.goal;  // resuming: keep the goal sampled before
    } else {
      ob::State* sample = si_->allocState();
      region->sampleGoal(sample);
      query.goal = to_pose(sample);
      si_->freeState(sample);
    }
  } else {
    OMPL_ERROR("%s: the goal must be a GoalState or a GoalSampleableRegion that can sample", getName().c_str());
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }

  try {
    if (!search_ || !same_pose(query.start, query_.start) || !same_pose(query.goal, query_.goal)) {
      free_tree_states();
      run_seed_ = seed_ != 0 ? seed_ : static_cast<std::uint64_t>(rng_.uniformInt(1, INT_MAX));
      query_ = query;
      search_ = planning::make_planner(planner_, context_, query_, run_seed_);
      search_->parameters() = settings_;
      search_->setup();
    }
    // The watch (never fires) publishes progress; then OMPL's condition.
    const auto termination =
        planning::Termination::watch(
            [this](const planning::Progress& p) {
              progress_iterations_ = p.iterations;
              progress_tree_size_ = p.tree_size;
              return false;
            },
            "progress") ||
        planning::Termination::custom([&ptc] { return ptc(); }, "OMPL PlannerTerminationCondition");
    const planning::PlannerStatus status = search_->solve(termination);
    const planning::PlannerResult& result = search_->result();
    if (status == planning::PlannerStatus::SolvedNotCertified)
      OMPL_WARN("%s: a path was found but not certified (%s); no path is returned", getName().c_str(),
                result.message.c_str());
    if (status == planning::PlannerStatus::InvalidStart || status == planning::PlannerStatus::InvalidGoal)
      OMPL_ERROR("%s: %s", getName().c_str(), result.message.c_str());
    // Not certified and not stopped by OMPL: the backend cannot certify.
    if (status == planning::PlannerStatus::SolvedNotCertified && !ptc()) return ob::PlannerStatus::ABORT;
    if (status != planning::PlannerStatus::CertifiedSolution) return to_ompl(status);
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    ob::State* state = si_->allocState();
    for (const auto& pose : result.path) {
      to_state(pose, state);
      path->append(state);  // copies the state
    }
    si_->freeState(state);
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  } catch (const std::exception& e) {
    OMPL_ERROR("%s: %s", getName().c_str(), e.what());
    search_.reset();
    return ob::PlannerStatus(ob::PlannerStatus::ABORT);
  }
}

const ob::State* RrrtAsOmplPlanner::tree_state(std::size_t vertex) const {
  const auto& tree = search_->result().tree;
  while (tree_states_.size() <= vertex) {
    ob::State* s = si_->allocState();
    to_state(tree[tree_states_.size()].pose, s);
    tree_states_.push_back(s);
  }
  return tree_states_[vertex];
}

void RrrtAsOmplPlanner::free_tree_states() {
  for (ob::State* s : tree_states_) si_->freeState(s);
  tree_states_.clear();
}

void RrrtAsOmplPlanner::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (!search_) return;
  const planning::PlannerResult& r = search_->result();
  const auto& space = *context_->space;
  // Vertices whose edge (or an ancestor's) failed certification are out.
  std::vector<bool> live(r.tree.size(), false);
  std::vector<unsigned> index(r.tree.size(), 0);
  for (std::size_t i = 0; i < r.tree.size(); ++i) {
    const auto& v = r.tree[i];
    const auto parent = static_cast<std::size_t>(v.parent);
    live[i] = !v.pruned && (v.parent < 0 || (parent < i && live[parent]));
    if (!live[i]) continue;
    const ob::PlannerDataVertex vertex(tree_state(i), static_cast<int>(v.tag));
    if (v.tag == planning::VertexTag::Start)
      index[i] = data.addStartVertex(vertex);
    else if (v.tag == planning::VertexTag::Goal)
      index[i] = data.addGoalVertex(vertex);
    else
      index[i] = data.addVertex(vertex);
    if (v.parent >= 0)
      data.addEdge(index[parent], index[i], ob::PlannerDataEdge(),
                   ob::Cost(space.distance(r.tree[parent].pose, v.pose)));
  }
  // Typed names as OMPL's Benchmark writes them ("NAME TYPE"); they become
  // columns rrrt_NAME of ompl_benchmark_statistics' runs table.
  auto& p = data.properties;
  auto integer = [&p](const std::string& name, std::uint64_t n) { p["rrrt " + name + " INTEGER"] = std::to_string(n); };
  auto real = [&p](const std::string& name, double x) { p["rrrt " + name + " REAL"] = planning::format_number(x); };
  const auto& s = r.stats;
  p["rrrt status STRING"] = planning::to_string(r.status);
  p["rrrt certified BOOLEAN"] = r.path_certified ? "1" : "0";
  integer("seed", r.seed);
  integer("iterations", s.iterations);
  integer("tree size", s.tree_size);
  integer("retraction count", s.retraction_count);
  integer("collision queries", s.collision_count);
  integer("contact queries", s.contact_count);
  integer("distance queries", s.distance_count);
  integer("clearance queries", s.clearance_count);
  real("total time", s.total_time);
  real("retraction time", s.retraction_time);
  real("linking time", s.linking_time);
  real("collision time", s.collision_time);
  real("contact time", s.contact_time);
  real("certification time", s.certification_time);
  real("path length disp", s.path_length);
}

}  // namespace rrrt::ompl_bridge

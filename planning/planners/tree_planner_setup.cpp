#include "planning/planners/tree_planner.h"

#include "geometry/input_error.h"

#include <cmath>
#include <limits>

namespace rrrt::planning {

void TreePlanner::declare_parameters() {
  auto& p = parameters_;
  p.declare_real("goal_bias", "probability", "chance that a sample is the goal", 0.05, 0, 1);
  p.declare_real("range", "DISP (scene units)",
                 "longest extension step (in the nearest-neighbour metric, see rotation_weight); inf extends all the "
                 "way to the sample (the paper's standard extension)",
                 std::numeric_limits<double>::infinity(), 0, std::numeric_limits<double>::infinity());
  p.declare_real("rotation_weight", "fraction",
                 "metric of nearest neighbours and range: DISP of the robot shrunk by this factor about its body "
                 "origin (1: DISP, the paper's; smaller: turning weighs less against moving, as in OMPL's SE(3) "
                 "distance); the discrete check and certification always use DISP",
                 1, 1e-6, 1);
  p.declare_auto_real("resolution", "DISP (scene units)",
                      "discrete motion check: no robot point moves farther between two checked configurations",
                      "1% of the position bounds' largest extent (OMPL's default)", 0,
                      std::numeric_limits<double>::infinity());
  p.declare_auto_real("contact_tolerance", "DISP (scene units)",
                      "contact search: width of the final bisection bracket for q_c", "1% of resolution", 0,
                      std::numeric_limits<double>::infinity());
  p.declare_auto_real("certify_min_clearance", "scene units",
                      "certification gives up where no robot point may move this far in a certified window",
                      "1e-7 x robot radius", 0, std::numeric_limits<double>::infinity());
  p.declare_integer("certify_max_steps", "clearance queries", "certification gives up after this many per motion",
                    100000, 1, 1000000000);
  p.declare_integer("certify_threads", "threads", "threads certifying the segments of a found path", 2, 1, 64);
  p.declare_bool("certify_background",
                 "certify tree edges on an idle core (lowest priority) while searching; same tree and path", true);
  p.declare_choice("nearest_neighbors",
                   "nearest-neighbour structure (both exact under the metric: DISP, see rotation_weight)", "kdtree",
                   nearest_neighbor_names());
  p.declare_integer("shortcut_attempts", "shortcuts",
                    "certified random shortcuts applied to a found path (0: the path as the tree gives it)", 0, 0,
                    1000000);
}

void TreePlanner::setup() {
  const LocalPlannerSettings local = read_parameters();
  strategy_->setup(parameters_, *context_);
  reset_run_state(local);
  is_setup_ = true;
  result_ = PlannerResult{};
  result_.planner = name_;
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
}

LocalPlannerSettings TreePlanner::read_parameters() {
  auto& p = parameters_;
  const Se3Space& space = *context_->space;
  goal_bias_ = p.real("goal_bias");
  range_ = p.real("range");
  if (!(range_ > 0)) throw InputError("parameter range: must be positive (inf for no limit), got " + p.text("range"));
  if (p.is_auto("resolution")) p.resolve_auto("resolution", 0.01 * space.max_extent());
  LocalPlannerSettings local;
  local.resolution = p.real("resolution");
  if (!(local.resolution > 0) || !std::isfinite(local.resolution))
    throw InputError("parameter resolution: must be a positive finite DISP step, got " + p.text("resolution"));
  if (p.is_auto("contact_tolerance")) p.resolve_auto("contact_tolerance", 0.01 * local.resolution);
  local.contact_tolerance = p.real("contact_tolerance");
  if (!(local.contact_tolerance > 0) || !std::isfinite(local.contact_tolerance))
    throw InputError("parameter contact_tolerance: must be positive and finite, got " + p.text("contact_tolerance"));
  if (p.is_auto("certify_min_clearance")) {
    const double r = space.metric().radius() > 0 ? space.metric().radius() : space.max_extent();
    p.resolve_auto("certify_min_clearance", 1e-7 * r);
  }
  local.certify_min_clearance = p.real("certify_min_clearance");
  if (!(local.certify_min_clearance > 0) || !std::isfinite(local.certify_min_clearance))
    throw InputError("parameter certify_min_clearance: must be positive and finite, got " +
                     p.text("certify_min_clearance"));
  local.certify_max_steps = static_cast<std::uint64_t>(p.integer("certify_max_steps"));
  local.certify_threads = static_cast<unsigned>(p.integer("certify_threads"));
  shortcut_attempts_ = static_cast<std::size_t>(p.integer("shortcut_attempts"));
  return local;
}

void TreePlanner::reset_run_state(const LocalPlannerSettings& local) {
  auto& p = parameters_;
  const Se3Space& space = *context_->space;
  background_.reset();  // it uses the old local planner's certifier
  stats_ = PlannerStatistics{};
  rng_ = std::make_unique<Rng>(seed_);
  checker_ = std::make_unique<MeteredBackend>(*context_->backend, stats_);
  certifier_ = std::make_unique<MeteredBackend>(context_->certifying_backend(), stats_);
  local_ = std::make_unique<LocalPlanner>(space, *checker_, *certifier_, local, stats_);
  if (p.flag("certify_background")) background_ = std::make_unique<BackgroundCertifier>(local_->certifier());
  // Nearest neighbours and range are measured with the search metric: DISP
  // itself, or DISP of the shrunk robot (the same translations, turns
  // weighing less).
  const double w = p.real("rotation_weight");
  std::shared_ptr<const geometry::DispMetric> search_metric = space.metric_ptr();
  if (w < 1) search_metric = std::make_shared<const geometry::DispMetric>(space.metric().scaled(w));
  for (Tree& t : trees_) {
    t.nn = make_nearest_neighbors(p.choice("nearest_neighbors"), search_metric);
    t.nn_to_vertex.clear();
    t.vertices.clear();
    t.order.clear();
  }
  active_ = 0;
  feed_turn_ = 0;
  connect_target_ = nullptr;
  pending_joins_.clear();
  solution_.clear();
  failed_path_.clear();
  failure_message_.clear();
  started_ = false;
  invalid_query_ = false;
  cannot_certify_ = false;
  strategy_->clear();
}

}  // namespace rrrt::planning

#pragma once
// One planning run by planner name, as `rrrt plan` and the Python module's
// plan() make it: the space and backends of a problem, the planner (rrrt's
// own, ompl:NAME or the omplapp:NAME baseline), its parameters, the
// termination, the result and its statistics. Plain types only: no OMPL,
// CGAL or FCL header.
#include "datasets/problem_file.h"
#include "geometry/collision_backend.h"
#include "geometry/scene.h"
#include "planning/base/planner.h"
#include "planning/base/planner_result.h"
#include "planning/base/termination.h"
#include "planning/certification/path_certification.h"
#include "planning/ompl/omplapp_setup.h"
#include "planning/space/se3_space.h"
#include "render/tree_drawing.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rrrt::app {

/// What OMPL.app reads of `problem` to set its planners up.
ompl_bridge::OmplAppCfg omplapp_cfg(const datasets::Problem& problem);

/// Seconds, when neither the caller nor the cfg's [benchmark] time_limit sets one.
constexpr double kDefaultTimeLimit = 60.0;

/// The problem's SE(3) space (its bounds, DISP over `scene`'s robot). Throws
/// InputError naming the problem file for degenerate or non-finite bounds.
std::shared_ptr<const planning::Se3Space> problem_space(const datasets::Problem& problem, const geometry::Scene& scene);

/// Certifies `path` in the problem's space with `certifier`'s clearance
/// queries (it must be the exact backend, "cgal"), as `rrrt check --certify`
/// does: segment by segment in path order, stopping at the first that is
/// not certified. Queries are counted into `stats`.
planning::PathCertification certify_problem_path(const datasets::Problem& problem, const geometry::Scene& scene,
                                                 const geometry::CollisionBackend& certifier,
                                                 const std::vector<geometry::Pose>& path,
                                                 planning::PlannerStatistics& stats);

/// What to run. Values are checked by the caller (`rrrt plan` names its
/// options, the Python module its keywords); PlanRun refuses what is left.
struct PlanRequest {
  /// rrt, ranged-rrt, rrrt, birrt, birrrt (planning::planner_list), ompl:NAME or omplapp:NAME.
  std::string planner = "portfolio";
  std::uint64_t seed = 1;
  /// Search backend: cgal, fcl or bullet; omplapp:NAME always uses fcl, as OMPL.app.
  /// Certification is always exact (cgal).
  std::string backend = "cgal";
  std::optional<double> time_limit;             ///< seconds, > 0 (default: the cfg's, else kDefaultTimeLimit)
  std::optional<double> memory_limit_mb;        ///< > 0 (default: none)
  std::optional<std::uint64_t> max_iterations;  ///< >= 1 (default: none); with it runs repeat bit for bit
  /// Planner parameters NAME=VALUE, applied in order after the defaults
  /// (planning::ParameterSet::set: InputError for an unknown name or a bad value).
  std::vector<std::pair<std::string, std::string>> params;
};

/// A planner built for a problem, its parameters set, ready to solve.
class PlanRun {
 public:
  /// Builds the space, the backends and the planner and applies
  /// request.params. Throws InputError (naming the cfg where the problem is
  /// at fault) for bad bounds, an unknown backend, planner or parameter.
  PlanRun(const datasets::Problem& problem, const geometry::Scene& scene, const PlanRequest& request);
  ~PlanRun();
  PlanRun(const PlanRun&) = delete;
  PlanRun& operator=(const PlanRun&) = delete;

  planning::Planner& planner() { return *planner_; }
  /// setup() and solve() until the time limit, the memory limit or the
  /// iteration budget fires, or `extra` (may be null, e.g. a progress watch)
  /// does. An invalid start or goal is an InputError naming the cfg; every
  /// other ending is the returned status.
  planning::PlannerStatus solve(const planning::Termination* extra = nullptr);
  const planning::PlannerResult& result() const { return planner_->result(); }

  double time_limit() const { return time_limit_; }
  const std::string& backend_name() const { return backend_name_; }
  const std::string& certifier_name() const { return certifier_name_; }
  /// The run's statistics and settings as `rrrt plan --stats-json` writes them.
  std::string stats_json() const;
  /// "rrrt on notch (seed 1): solved in ..." as `rrrt plan` prints it.
  std::string summary() const;

 private:
  const datasets::Problem& problem_;
  PlanRequest request_;
  double time_limit_ = kDefaultTimeLimit;
  std::string backend_name_, certifier_name_;
  std::unique_ptr<ompl_bridge::OmplAppPlannerSetup> omplapp_setup_;
  std::unique_ptr<planning::Planner> planner_;
};

/// The tree of a result as the tree file and the renderer take it (roots
/// and reached samples, start and goal included, are free samples).
render::TreeDrawing tree_drawing(const planning::PlannerResult& result);

}  // namespace rrrt::app

#pragma once
// An rrrt planner as an OMPL planner: any planner of planning/planner_factory.h
// (the portfolio by default, RRRT by name) behind ompl::base::Planner, for
// OMPL users' own SimpleSetup, Benchmark and SpaceInformation on SE(3). This header
// includes OMPL; link rrrt::ompl.
#include "geometry/collision_backend.h"
#include "geometry/scene.h"
#include "planning/base/parameter_set.h"
#include "planning/base/planner.h"
#include "planning/base/planning_context.h"

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rrrt::ompl_bridge {

/// The robot position bounds of an SE(3) SpaceInformation (world frame).
/// Throws InputError when the SI's state space is not an SE3StateSpace.
geometry::Bounds3 se3_bounds(const ompl::base::SpaceInformation& si);

/// A PlanningContext for `scene` (robot mesh in its body frame, obstacles in
/// the world frame, scene units) with position bounds `bounds`: the DISP
/// metric over the robot's hull, the search backend `backend` ("cgal",
/// exact, the default; or "fcl") and, when that backend is not exact, the
/// exact "cgal" backend as certifier, so returned paths are always certified
/// exactly. Throws InputError for an unusable scene or an unknown backend.
std::shared_ptr<const planning::PlanningContext> make_planning_context(const geometry::Bounds3& bounds,
                                                                       const geometry::Scene& scene,
                                                                       const std::string& backend = "cgal");

/// Short description: rrrt's planners as an ompl::base::Planner on SE(3):
/// RRRT (L. Zhang and D. Manocha, "An Efficient Retraction-based RRT
/// Planner", ICRA 2008, doi:10.1109/ROBOT.2008.4543782), its bidirectional
/// form, basic RRT, and the portfolio that races them (the default).
///
/// RRRT needs exact contact queries (the closest feature pairs and which
/// side of them is free), which an OMPL StateValidityChecker cannot give, so
/// the planner takes rrrt's model of the robot and the obstacles besides
/// the SpaceInformation: a PlanningContext (backends and DISP metric), or a
/// Scene of meshes from which it builds one (make_planning_context). The
/// search and the certification use that model only; the SI's validity
/// checker and motion validator are not consulted (OMPL's Benchmark still
/// uses them for its "correct solution" columns). Give the SI a
/// BackendValidityChecker over the same backend to keep both views alike.
///
/// - Space: the SI's state space must be an SE3StateSpace; its position
///   bounds replace the context's (read in setup()). States map to poses by
///   to_pose()/to_state() (world frame pose of the robot's body frame).
/// - Query: the ProblemDefinition's first start state (others are ignored,
///   with a warning) and its goal: a GoalState, or one state sampled from a
///   GoalSampleableRegion. The path ends exactly at that goal state.
/// - Termination: the PlannerTerminationCondition, wrapped in an rrrt
///   Termination (evaluated every iteration and inside the retraction and
///   the certification loops).
/// - Result: EXACT_SOLUTION only with a path whose every segment the
///   context's certifying (exact) backend certified by conservative
///   advancement; that path is added to the ProblemDefinition as a
///   geometric::PathGeometric. A path that could not be certified is not
///   returned (TIMEOUT; ABORT when the condition had not fired, i.e. the
///   certifier cannot certify at all; a warning names the reason). Start or
///   goal in collision or out of bounds: INVALID_START / INVALID_GOAL.
///   Exceptions from rrrt (bad parameter values) become ABORT with an
///   OMPL_ERROR message. solve() again resumes the search; clear() drops it.
/// - Parameters: every parameter of the rrrt planner, as OMPL string
///   parameters of the same snake_case name (values checked by rrrt:
///   a bad value throws InputError from setParam), plus "seed". OMPL's
///   Benchmark records them as the planner's settings. Changing one after a
///   solve() restarts the search at the next solve().
/// - Seed: "seed" = 0 (the default) draws each run's seed from an
///   ompl::RNG, so ompl::RNG::setSeed() makes a whole benchmark
///   reproducible and successive runs differ; a non-zero seed makes every
///   run after clear() repeat the same search.
/// - PlannerData: the tree (two for the bidirectional planners: the goal
///   tree's root is a goal vertex), pruned subtrees (whose edge failed
///   certification) left out; vertex tags are planning::VertexTag values,
///   edge weights DISP. Its properties hold the run's rrrt statistics
///   ("rrrt seed INTEGER", "rrrt retraction time REAL", ...), which OMPL's
///   Benchmark copies into each run's row.
/// - Progress properties "rrrt iterations INTEGER" and "rrrt tree size
///   INTEGER", read by OMPL's Benchmark while solve() runs (from another
///   thread: atomics the search updates every iteration).
/// Limitations: one start and one goal per search; the portfolio (the
/// default) runs its members on threads of its own, the others on the caller's.
class RrrtAsOmplPlanner : public ompl::base::Planner {
 public:
  /// `planner` names the rrrt planner (planning::planner_list(): the default
  /// "portfolio", "rrrt", "birrrt", "rrt", "birrt"); OMPL's name is
  /// "RRRTPortfolio", "RRRT", "BiRRRT", else "rrrt_NAME" (so rrrt's basic RRT
  /// is not taken for OMPL's RRT).
  RrrtAsOmplPlanner(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const planning::PlanningContext> context,
                    const std::string& planner = "portfolio");
  /// From meshes: make_planning_context(se3_bounds(*si), scene, backend).
  RrrtAsOmplPlanner(const ompl::base::SpaceInformationPtr& si, const geometry::Scene& scene,
                    const std::string& backend = "cgal", const std::string& planner = "portfolio");
  ~RrrtAsOmplPlanner() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// The rrrt parameters (the values OMPL's setParam writes). Changed here,
  /// they take effect at the next new search (after clear()).
  planning::ParameterSet& rrrtParameters() { return settings_; }
  /// The last search's rrrt result (tree, path, statistics, settings, seed);
  /// empty before the first solve() and after clear().
  const planning::PlannerResult& rrrtResult() const;
  /// The model the planner searches in (bounds from the SI after setup()).
  const planning::PlanningContext& context() const { return *context_; }

 private:
  void declare_ompl_parameters();
  void set_setting(const std::string& name, const std::string& value);
  const ompl::base::State* tree_state(std::size_t vertex) const;
  void free_tree_states();

  std::string planner_;  // rrrt name
  std::shared_ptr<const planning::PlanningContext> context_;
  planning::ParameterSet settings_;  // declared by the rrrt planner
  std::uint64_t seed_ = 0;           // 0: draw from rng_
  ompl::RNG rng_;
  std::unique_ptr<planning::Planner> search_;  // the current search (null: none)
  planning::PlanningQuery query_;              // the search's query
  std::uint64_t run_seed_ = 0;
  planning::PlannerResult empty_result_;
  mutable std::vector<ompl::base::State*> tree_states_;  // PlannerData's states, by tree vertex
  // Progress of the running search, for OMPL's progress properties.
  std::atomic<std::uint64_t> progress_iterations_{0};
  std::atomic<std::size_t> progress_tree_size_{0};
};

}  // namespace rrrt::ompl_bridge

namespace rrrt::ompl_bridge {
/// The former name, kept for old code: it said "RRRT", but the class runs
/// any rrrt planner, the portfolio by default.
using RetractionRrt [[deprecated("RetractionRrt is now rrrt::ompl_bridge::RrrtAsOmplPlanner")]] = RrrtAsOmplPlanner;
}  // namespace rrrt::ompl_bridge

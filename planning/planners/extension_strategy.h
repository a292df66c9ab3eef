#pragma once
// The plug-in point of tree planners: how the tree grows toward a sample.
// Basic RRT and RRRT share one loop (TreePlanner) and differ only here
// (the paper's Algorithm 1 against the standard RRT extension).
#include "geometry/pose.h"
#include "planning/base/metered_backend.h"
#include "planning/base/parameter_set.h"
#include "planning/base/planner_result.h"
#include "planning/base/planning_context.h"
#include "planning/base/termination.h"
#include "planning/certification/local_planner.h"
#include "planning/nearest/nearest_neighbors.h"
#include "planning/space/random.h"
#include "planning/space/se3_space.h"

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace rrrt::planning {

constexpr std::size_t kNoVertex = std::numeric_limits<std::size_t>::max();

/// Outcome of one standard RRT extension step.
struct Extension {
  enum class Outcome {
    Reached,   ///< the motion to the target passed the discrete check: the target was added
    Advanced,  ///< it collided: q_c (last free before contact) was added
    Trapped,   ///< nothing added (contact at once, or the target is already in the tree)
  };
  Outcome outcome = Outcome::Trapped;
  std::size_t from = kNoVertex;    ///< the tree vertex extended
  std::size_t vertex = kNoVertex;  ///< the vertex added (kNoVertex when trapped)
};

/// Where a standard extension whose motion fails the discrete check stops.
enum class ExtendStop {
  Contact,    ///< at q_c bisected to contact_tolerance (the paper's)
  LastValid,  ///< at the discrete check's last valid configuration (OMPL's KPIECE1, SBL)
  Reached,    ///< nowhere: all or nothing, the check target first (OMPL's RRT, RRTConnect)
};

/// What the tree planner hands an extension strategy, the host of the
/// plug-in: the problem, the run's tools, the tree being grown and the
/// budget; implemented by TreePlanner.
/// Vertex ids index vertices(); nearest-neighbour queries see live vertices
/// only (not pruned ones) and answer exactly under the planner's
/// nearest-neighbour metric (DISP, or DISP of the shrunk robot: the
/// `rotation_weight` parameter).
class ExtensionHost {
 public:
  virtual ~ExtensionHost() = default;

  // The problem.
  virtual const Se3Space& space() const = 0;
  virtual const PlanningContext& context() const = 0;
  virtual const PlanningQuery& query() const = 0;
  virtual const ParameterSet& parameters() const = 0;

  // Tools, all counting into statistics().
  virtual LocalPlanner& local_planner() = 0;
  /// The search backend (collision and contact queries), counted.
  virtual MeteredBackend& backend() = 0;
  virtual Rng& rng() = 0;
  /// The run's statistics: strategies add their own (retraction time and count).
  virtual PlannerStatistics& statistics() = 0;

  // The tree.
  virtual const std::vector<TreeVertex>& vertices() const = 0;
  virtual Neighbor nearest(const geometry::Pose& q) = 0;
  virtual std::vector<Neighbor> k_nearest(const geometry::Pose& q, std::size_t k) = 0;
  virtual std::vector<Neighbor> within_radius(const geometry::Pose& q, double radius) = 0;
  /// Adds a vertex (the caller has validated the edge parent -> q by the
  /// local planner). A pose equal to the goal (bit for bit) is tagged Goal
  /// and queued for the goal check. Returns its id.
  virtual std::size_t add_vertex(const geometry::Pose& q, std::size_t parent, VertexTag tag) = 0;

  // The standard RRT extension (paper Sec. IV-A), for strategies to compose.
  /// From vertex `from` toward `target`: if the motion passes the discrete
  /// check, add `target` (tagged `tag`); else, by `stop`, add q_c (tagged
  /// Contact) if it is not the start itself, or nothing (ExtendStop).
  virtual Extension extend_from(std::size_t from, const geometry::Pose& target, VertexTag tag,
                                ExtendStop stop = ExtendStop::Contact) = 0;
  /// From the nearest live vertex toward `target`, first cut to the planner's
  /// range (the target is moved to parameter range / d along the motion, d
  /// the nearest-neighbour metric's distance).
  virtual Extension extend(const geometry::Pose& target, VertexTag tag, ExtendStop stop = ExtendStop::Contact) = 0;

  // The budget.
  /// The planner's termination condition, evaluated now (long inner loops,
  /// such as the retraction's, must call it each iteration).
  virtual bool should_stop() = 0;
  virtual const Termination& termination() const = 0;
  virtual Progress progress() const = 0;
};

/// How a tree grows toward a sample q_r (one call per main-loop iteration).
class ExtensionStrategy {
 public:
  virtual ~ExtensionStrategy() = default;
  virtual std::string name() const = 0;
  /// Declares the strategy's parameters (once, from the planner's constructor).
  virtual void declare_parameters(ParameterSet& parameters) { (void)parameters; }
  /// Reads and validates them, resolving "auto" values (from the planner's
  /// setup(); throws InputError).
  virtual void setup(ParameterSet& parameters, const PlanningContext& context) {
    (void)parameters;
    (void)context;
  }
  /// Grows the tree toward q_r; `goal_sample` is true when q_r is the goal
  /// drawn by the goal bias.
  virtual void extend(const geometry::Pose& q_r, bool goal_sample, ExtensionHost& host) = 0;
  /// Drops state kept between calls (the planner's clear()).
  virtual void clear() {}
};

}  // namespace rrrt::planning

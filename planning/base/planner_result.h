#pragma once
// What a planning run returns, as plain data: render/, `rrrt bench` and the
// file writers read only this (and the Scene), never a planner's internals.
#include "geometry/pose.h"
#include "planning/base/parameter_set.h"
#include "planning/base/planner_status.h"
#include "planning/base/termination.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rrrt::planning {

/// How a tree vertex came to be (the paper's Figure 6 colours nodes by it).
enum class VertexTag {
  Start,        ///< the query's start (a root)
  FreeSample,   ///< a sample (or the range-limited step toward it) reached by a free motion
  Contact,      ///< q_c: the last free configuration before contact on a motion toward a sample
  Retracted,    ///< q_d: a configuration produced by the retraction step (RRRT)
  Enhancement,  ///< an extra sample of vertex enhancement (RRRT, paper Sec. VI-A)
  Goal,         ///< the query's goal, reached
};

/// "start", "free", "contact", "retracted", "enhancement", "goal" (the tree file's tags).
std::string to_string(VertexTag tag);
/// Inverse of to_string; false for an unknown word.
bool parse_vertex_tag(const std::string& word, VertexTag& tag);

/// One vertex of a search tree.
struct TreeVertex {
  geometry::Pose pose;       ///< world frame
  std::int64_t parent = -1;  ///< index of the parent vertex; -1 for a root
  VertexTag tag = VertexTag::FreeSample;
  double time = 0;  ///< seconds since the run's first solve() began, at insertion
  /// The edge from the parent failed certification (a collision or an
  /// uncertifiable graze was found on it): this vertex and its subtree are
  /// out of the search from then on. Kept for figures and statistics.
  bool pruned = false;
  /// The edge from the parent was certified free (MotionCertifier).
  bool certified = false;
};

/// Counters and times of one run, as in the paper's Table III. Times are
/// wall-clock seconds of this run; counts are of this run's own calls (not a
/// backend's global counters), so runs that share a backend stay separate.
struct PlannerStatistics {
  double total_time = 0;         ///< inside solve()
  std::uint64_t iterations = 0;  ///< main-loop iterations (samples drawn)

  double retraction_time = 0;  ///< in the retraction step (RRRT's Optimize)
  std::uint64_t retraction_count = 0;
  double linking_time = 0;  ///< in local-planner calls (motion checks, contact searches)
  std::uint64_t linking_count = 0;

  double collision_time = 0;  ///< in the backend's collision queries
  std::uint64_t collision_count = 0;
  double contact_time = 0;  ///< in contact queries (RRRT)
  std::uint64_t contact_count = 0;
  double distance_time = 0;  ///< in distance queries
  std::uint64_t distance_count = 0;
  double clearance_time = 0;  ///< in clearance queries (certification), summed over its threads
  std::uint64_t clearance_count = 0;

  /// Tree-walk tests (bounding-volume and primitive pairs) of the run's
  /// collision queries, and of its distance, contact and clearance queries
  /// (certification's included): its geometric effort.
  std::uint64_t collision_tests = 0;
  std::uint64_t proximity_tests = 0;

  double nearest_time = 0;  ///< in nearest-neighbour queries
  std::uint64_t nearest_count = 0;
  /// Their effort: cheap bounds (embedded distances, index boxes) and exact
  /// DISP evaluations (NearestNeighborCounters).
  std::uint64_t nearest_bounds = 0;
  std::uint64_t nearest_distances = 0;

  double certification_time = 0;  ///< certifying returned paths (wall time)
  std::uint64_t certified_segments = 0;
  std::uint64_t refuted_segments = 0;      ///< certification found a collision on the edge
  std::uint64_t uncertified_segments = 0;  ///< certification could not decide (grazing, step limit, no clearance query)
  /// Path edges whose answer the background certifier had ready (they
  /// count in the segments and query counts above, not in
  /// certification_time), and the seconds its thread spent certifying tree
  /// edges during the search, answers used or not (CPU on another core).
  std::uint64_t background_certified_segments = 0;
  double background_certification_time = 0;
  /// The part of the counts above that certification made, in search_work's
  /// units (query_work of its tests and queries): search_work leaves it out.
  std::uint64_t certification_work = 0;

  double shortcut_time = 0;  ///< certified path shortcutting after the solution
  std::uint64_t shortcut_attempts = 0;
  std::uint64_t shortcuts_accepted = 0;

  std::size_t tree_size = 0;     ///< vertices, pruned ones included
  double path_length = 0;        ///< sum of DISP over the path's segments (0 without a path)
  std::size_t memory_bytes = 0;  ///< estimate of the planner's data at the end
};

/// Queries' effort in units of about one collision-walk test: their
/// tree-walk tests (a proximity test, which computes distances, counts 4)
/// and a fixed charge per query.
std::uint64_t query_work(std::uint64_t collision_tests, std::uint64_t proximity_tests, std::uint64_t queries);

/// A run's search effort in units of about one collision-walk test:
/// query_work of its queries and its nearest-neighbour queries' own counted
/// effort (a charge per query, 0.4 per cheap bound, 6 per exact DISP), less
/// what certifying found paths took (certification_work). About
/// proportional to the search's time, but it depends only on what the
/// search did, never on the clock, so a race decided by work
/// (PortfolioPlanner) has the same winner on any machine. Certification is
/// left out so that a race's other members stop at the work the winner
/// needed to find its path, not to find and certify it (and wait while it
/// certifies). Backends that count no tests (FCL) leave the per-query
/// charges.
std::uint64_t search_work(const PlannerStatistics& stats);

/// The result of a run.
struct PlannerResult {
  std::string planner;  ///< e.g. "rrt"
  PlannerStatus status = PlannerStatus::Timeout;
  StopReason stop_reason = StopReason::None;  ///< what ended the last solve()
  std::vector<geometry::Pose> path;           ///< start ... goal (empty when none)
  /// Every segment certified. Implies CertifiedSolution, except for the
  /// baseline planners (omplapp:NAME), whose DiscreteSolution is OMPL's own
  /// answer and whose path may not certify (see path_check).
  bool path_certified = false;
  /// Baseline planners (and ompl:NAME): the certification's verdict on the
  /// returned path, "certified", "collides at segment k, s = ..." or "not
  /// certified: ..."; empty without a path.
  std::string path_check;
  std::vector<TreeVertex> tree;
  PlannerStatistics stats;
  std::uint64_t seed = 0;
  std::vector<Setting> settings;  ///< every parameter, with the value actually used
  std::string message;            ///< detail, e.g. why a path is not certified
};

}  // namespace rrrt::planning

#pragma once
// The RRT loop shared by every tree planner; the extension is a plug-in.
#include "planning/base/planner.h"
#include "planning/certification/background_certifier.h"
#include "planning/certification/certification_order.h"
#include "planning/planners/extension_strategy.h"

#include <chrono>
#include <memory>
#include <optional>

namespace rrrt::planning {

/// A single-tree RRT (LaValle's rapidly-exploring random tree) whose growth
/// step is an ExtensionStrategy: the standard extension makes basic RRT, the
/// retraction-based one makes RRRT (Zhang & Manocha, "An Efficient
/// Retraction-based RRT Planner", ICRA 2008, Alg. 1).
///
/// Loop (each iteration): stop if the termination condition holds; draw q_r
/// (the goal with probability goal_bias, else uniform in the space); let the
/// strategy extend the tree toward it; when a vertex equal to the goal was
/// added, extract the path and certify every edge not certified before
/// (MotionCertifier, on certify_threads threads, in path order). An edge that fails (a collision, or
/// a graze certification cannot pass) prunes its child's subtree from the
/// search and the loop goes on, so a path is reported as CertifiedSolution only
/// when every segment is certified. When the budget ends with only failed
/// paths, the status is SolvedNotCertified with the last such path; it ends
/// at once with that status when the certifying backend cannot certify at
/// all (no exact clearance query), since planning on could not change that.
///
/// Parameters (declared in the constructor; the strategy adds its own):
///   goal_bias           probability, default 0.05 (OMPL's)
///   range               DISP, default inf: extend all the way to q_r (the paper's
///                       standard extension); a finite value moves q_r to
///                       parameter range / DISP(q_n, q_r) first
///   resolution          DISP, default auto = 1% of the position bounds'
///                       largest extent (OMPL's default motion-check resolution)
///   contact_tolerance   DISP, default auto = 1% of resolution
///   certify_min_clearance  scene units, default auto = 1e-7 x robot radius
///   certify_max_steps   clearance queries per certified motion, default 100000
///   certify_threads     threads certifying a found path's segments, default 2
///   certify_background  certify tree edges on an idle core during the
///                       search (BackgroundCertifier), default true
///   nearest_neighbors   kdtree (default) | brute
///   shortcut_attempts   certified random shortcuts applied to the solution,
///                       default 0 (the paper reports unshortened paths)
/// Start and goal: outside the bounds or in collision gives InvalidStart /
/// InvalidGoal from solve() (and result().message says which check failed).
///
/// Bidirectional mode (TreeMode::Bidirectional, beyond the paper; RRT-Connect's
/// structure with the same extension strategy in both trees): one tree is
/// rooted at the start, one at the goal. Each iteration grows one tree toward
/// the sample with the strategy (the trees alternate), then the connect step
/// grows the other tree toward the newest vertex q_new with the same strategy:
/// when it adds q_new itself (a free motion reached it) the trees are joined,
/// and the joined path is certified edge by edge as above. A goal-biased
/// sample is the other tree's root. result().tree lists the start tree, then
/// the goal tree (its parents offset, its root tagged Goal).
/// One tree or two (see the class comment).
enum class TreeMode { Single, Bidirectional };

class TreePlanner : public Planner {
 public:
  TreePlanner(std::string name, std::shared_ptr<const PlanningContext> context, PlanningQuery query,
              std::unique_ptr<ExtensionStrategy> strategy, std::uint64_t seed, TreeMode mode = TreeMode::Single);
  ~TreePlanner() override;

  std::string name() const override { return name_; }
  void setup() override;
  PlannerStatus solve(const Termination& termination) override;
  void clear() override;
  const PlannerResult& result() const override { return result_; }

  const PlanningContext& context() const { return *context_; }
  const PlanningQuery& query() const { return query_; }
  const ExtensionStrategy& strategy() const { return *strategy_; }
  std::uint64_t seed() const { return seed_; }
  TreeMode mode() const { return mode_; }

 private:
  class ActiveTreeHost;  // the ExtensionHost handed to the strategy (active_tree_host.h)
  friend class ActiveTreeHost;

  /// One search tree: its vertices and their nearest-neighbour structure.
  struct Tree {
    std::vector<TreeVertex> vertices;
    std::unique_ptr<NearestNeighbors> nn;
    std::vector<std::size_t> nn_to_vertex;  // nn id -> vertex id
    CertificationOrder order;               // of its edges, for the background certifier
  };
  /// A found join: a start-tree vertex and the goal-tree vertex at the same
  /// pose (kNoVertex in single mode, where the start-tree vertex is the goal).
  struct Join {
    std::size_t start_vertex;
    std::size_t goal_vertex;
  };
  /// An edge of a joined path: tree `tree`'s edge parent -> child.
  struct PathEdge {
    int tree;
    std::size_t parent, child;
  };
  /// The path a join makes: its poses, and its edges in path order.
  struct JoinedPath {
    std::vector<geometry::Pose> poses;
    std::vector<PathEdge> edges;
  };
  /// The answers for a joined path's edges not certified yet: the background
  /// certifier's (by path edge), and those certified on the path's threads.
  struct EdgeAnswers {
    std::vector<std::optional<Certification>> from_background;  // one per path edge
    std::vector<std::size_t> certified_now;                     // the path edges certified here, in path order
    std::vector<Certification> found;                           // their answers, up to the first that fails
  };
  enum class JoinOutcome { Solved, Refuted, Interrupted };

  // Set-up (tree_planner_setup.cpp).
  void declare_parameters();
  /// Reads and validates the parameters, resolving "auto" values.
  LocalPlannerSettings read_parameters();
  void reset_run_state(const LocalPlannerSettings& local);

  // The shared loop (tree_planner.cpp).
  /// The first solve(): checks the query and plants the roots.
  void start_search(std::chrono::steady_clock::time_point now);
  /// Iterates until a path is certified, certification proves impossible,
  /// or `termination` fires (the reason returned).
  StopReason search(const Termination& termination);
  /// One iteration: a sample, the strategy's extension toward it and, in
  /// bidirectional mode, the connect step.
  void grow_once();
  /// Ends a solve() call: no more interrupts, the background worker paused.
  void stop_search(std::chrono::steady_clock::time_point solve_start);
  /// The status a run ends with (a found solution makes `reason` Solution).
  PlannerStatus run_status(StopReason& reason) const;
  bool should_stop() const;
  Progress progress() const;
  double elapsed() const;

  /// Checks the start and the goal (tree_query_check.cpp).
  bool check_query();

  // Growing the active tree (tree_growth.cpp).
  Tree& active() { return trees_[active_]; }
  std::size_t add_vertex(const geometry::Pose& q, std::size_t parent, VertexTag tag);
  Neighbor nearest(const geometry::Pose& q);
  std::vector<Neighbor> k_nearest(const geometry::Pose& q, std::size_t k);
  std::vector<Neighbor> within_radius(const geometry::Pose& q, double radius);
  /// Runs a query on the active tree's structure (returning a Neighbor or a
  /// vector of them): ids made vertex ids, its time and effort counted in
  /// the statistics.
  template <class Query>
  auto query_nearest(Query&& query);

  // Joins (tree_joins.cpp).
  /// Queues the join a new vertex `id` at `q` makes, if any: the goal in
  /// single mode (`tag` becomes Goal), the other tree in bidirectional mode.
  void queue_join(const geometry::Pose& q, std::size_t id, VertexTag& tag);
  /// Grows the other tree toward the active tree's vertex `new_vertex`.
  void connect_step(std::size_t new_vertex);
  /// Certifies the queued joins in turn until one solves or is interrupted.
  void settle_pending_joins();

  // Certifying a join's path (join_certification.cpp).
  /// Certifies the joined path edge by edge; a failing edge prunes its child.
  JoinOutcome try_join(const Join& join);
  /// The vertices from the root of `tree` to `vertex`, root first.
  std::vector<std::size_t> chain_to(int tree, std::size_t vertex) const;
  JoinedPath joined_path(const Join& join) const;
  /// Says the certification's start to the termination condition once; the
  /// progress the certification reports.
  Progress certification_progress() const;
  /// Answers for the path's uncertified edges, the background certifier's
  /// first, the rest certified here in path order.
  EdgeAnswers certify_edges(const std::vector<PathEdge>& edges, const Progress& progress_now);
  /// Records a failed edge's answer: prunes the child, or (interrupted,
  /// unsupported) keeps the tree.
  JoinOutcome reject_join(const Join& join, const JoinedPath& path, std::size_t edge, const Certification& c);
  /// `path` after shortcut_attempts certified random shortcuts.
  std::vector<geometry::Pose> shortcut(std::vector<geometry::Pose> path, const Progress& progress_now);

  // The background certifier's feed (background_feed.cpp).
  /// Hands the background certifier its next few edges (CertificationOrder).
  void feed_background();
  /// The background certifier's key of the edge into `child` of tree `tree`.
  static std::uint64_t edge_key(int tree, std::size_t child);

  // Pruning (tree_pruning.cpp).
  void prune(int tree, std::size_t vertex);
  void rebuild_nearest(Tree& tree);

  /// Fills result() (tree_result.cpp).
  void publish(PlannerStatus status, StopReason reason);

  std::string name_;
  std::shared_ptr<const PlanningContext> context_;
  PlanningQuery query_;
  std::unique_ptr<ExtensionStrategy> strategy_;
  std::uint64_t seed_;
  TreeMode mode_;

  bool is_setup_ = false;
  double goal_bias_ = 0.05;
  double range_ = 0;
  std::size_t shortcut_attempts_ = 0;

  // Run state (dropped by clear()).
  PlannerStatistics stats_;
  std::unique_ptr<Rng> rng_;
  std::unique_ptr<MeteredBackend> checker_, certifier_;
  std::unique_ptr<LocalPlanner> local_;
  std::unique_ptr<BackgroundCertifier> background_;  // after local_: uses its certifier
  Tree trees_[2];      // [0] rooted at the start; [1] at the goal (bidirectional mode only)
  int active_ = 0;     // the tree the strategy grows now
  int feed_turn_ = 0;  // the tree feed_background() takes an edge from first
  // The connect step's target: a vertex added to the active tree at exactly
  // this pose joins the trees (with connect_peer_ of the other tree).
  const geometry::Pose* connect_target_ = nullptr;
  std::size_t connect_peer_ = 0;
  std::vector<Join> pending_joins_;
  std::vector<geometry::Pose> solution_, failed_path_;
  std::string failure_message_;
  bool started_ = false;
  bool invalid_query_ = false;
  bool cannot_certify_ = false;
  PlannerStatus query_status_ = PlannerStatus::Timeout;
  std::chrono::steady_clock::time_point run_start_{};
  const Termination* termination_ = nullptr;
  std::unique_ptr<ActiveTreeHost> host_;
  PlannerResult result_;
};

}  // namespace rrrt::planning

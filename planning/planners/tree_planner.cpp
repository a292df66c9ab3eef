#include "planning/planners/tree_planner.h"

#include "geometry/input_error.h"
#include "planning/space/interpolation.h"
#include "planning/planners/path_shortcut.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <sstream>

namespace rrrt::planning {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The background certifier's key of the edge into `child` of tree `tree`.
std::uint64_t edge_key(int tree, std::size_t child) {
  return (static_cast<std::uint64_t>(tree) << 40) | static_cast<std::uint64_t>(child);
}

bool same_pose(const geometry::Pose& a, const geometry::Pose& b) {
  return a.translation == b.translation && a.rotation.coeffs() == b.rotation.coeffs();
}

std::string pose_text(const geometry::Pose& q) {
  std::ostringstream o;
  o.precision(10);
  o << "(" << q.translation.x() << ", " << q.translation.y() << ", " << q.translation.z() << ")";
  return o.str();
}

// A nearest-neighbour structure's ids made tree vertex ids.
void to_vertex_ids(const std::vector<std::size_t>& ids, Neighbor& n) { n.id = ids[n.id]; }
void to_vertex_ids(const std::vector<std::size_t>& ids, std::vector<Neighbor>& out) {
  for (Neighbor& n : out) to_vertex_ids(ids, n);
}

}  // namespace

// Defined before Context, which calls it (a deduced return type).
template <class Query>
auto TreePlanner::query_nearest(Query&& query) {
  const auto t0 = Clock::now();
  const NearestNeighbors& nn = *active().nn;
  const NearestNeighborCounters before = nn.counters();
  auto out = query(nn);
  to_vertex_ids(active().nn_to_vertex, out);
  const NearestNeighborCounters& after = nn.counters();
  stats_.nearest_time += seconds_since(t0);
  ++stats_.nearest_count;
  stats_.nearest_bounds += after.embedded_distances - before.embedded_distances + after.box_bounds - before.box_bounds;
  stats_.nearest_distances += after.exact_distances - before.exact_distances;
  return out;
}

// ---------------------------------------------------------------------------
// The ExtensionContext a strategy sees: forwards to the planner's run state.
class TreePlanner::Context : public ExtensionContext {
 public:
  explicit Context(TreePlanner& p) : p_(p) {}
  const Se3Space& space() const override { return *p_.context_->space; }
  const PlanningContext& context() const override { return *p_.context_; }
  const PlanningQuery& query() const override { return p_.query_; }
  const ParameterSet& parameters() const override { return p_.parameters_; }
  LocalPlanner& local_planner() override { return *p_.local_; }
  MeteredBackend& backend() override { return *p_.checker_; }
  Rng& rng() override { return *p_.rng_; }
  PlannerStatistics& statistics() override { return p_.stats_; }
  const std::vector<TreeVertex>& vertices() const override { return p_.trees_[p_.active_].vertices; }
  Neighbor nearest(const geometry::Pose& q) override { return p_.nearest(q); }
  std::vector<Neighbor> k_nearest(const geometry::Pose& q, std::size_t k) override {
    return p_.query_nearest([&](const NearestNeighbors& nn) { return nn.k_nearest(q, k); });
  }
  std::vector<Neighbor> within_radius(const geometry::Pose& q, double radius) override {
    return p_.query_nearest([&](const NearestNeighbors& nn) { return nn.within_radius(q, radius); });
  }
  std::size_t add_vertex(const geometry::Pose& q, std::size_t parent, VertexTag tag) override {
    return p_.add_vertex(q, parent, tag);
  }
  Extension extend_from(std::size_t from, const geometry::Pose& target, VertexTag tag, ExtendStop stop) override {
    Extension e;
    e.from = from;
    const geometry::Pose start = p_.active().vertices.at(from).pose;
    if (stop == ExtendStop::Reached) {
      if (p_.local_->check_motion(start, target)) {
        e.outcome = Extension::Outcome::Reached;
        e.vertex = p_.add_vertex(target, from, tag);
      }
      return e;
    }
    const ContactSearch cs = p_.local_->find_contact(start, target, stop == ExtendStop::Contact);
    if (!cs.collided) {
      e.outcome = Extension::Outcome::Reached;
      e.vertex = p_.add_vertex(target, from, tag);
    } else if (cs.s_free > 0 && space().distance(start, cs.last_free) > 0) {
      e.outcome = Extension::Outcome::Advanced;
      e.vertex = p_.add_vertex(cs.last_free, from, VertexTag::Contact);
    }
    return e;
  }
  Extension extend(const geometry::Pose& target, VertexTag tag, ExtendStop stop) override {
    const Neighbor n = p_.nearest(target);
    if (!(n.distance > 0)) {
      Extension e;
      e.from = n.id;
      return e;  // already in the tree
    }
    geometry::Pose t = target;
    if (n.distance > p_.range_) t = interpolate(p_.active().vertices[n.id].pose, target, p_.range_ / n.distance);
    return extend_from(n.id, t, tag, stop);
  }
  bool should_stop() override { return p_.termination_ != nullptr && (*p_.termination_)(p_.progress()); }
  const Termination& termination() const override {
    static const Termination never;
    return p_.termination_ != nullptr ? *p_.termination_ : never;
  }
  Progress progress() const override { return p_.progress(); }

 private:
  TreePlanner& p_;
};

// ---------------------------------------------------------------------------

TreePlanner::TreePlanner(std::string name, std::shared_ptr<const PlanningContext> context, PlanningQuery query,
                         std::unique_ptr<ExtensionStrategy> strategy, std::uint64_t seed, TreeMode mode)
    : name_(std::move(name)),
      context_(std::move(context)),
      query_(query),
      strategy_(std::move(strategy)),
      seed_(seed),
      mode_(mode) {
  if (!context_ || !context_->space || !context_->backend) throw std::logic_error("TreePlanner: incomplete context");
  if (!strategy_) throw std::logic_error("TreePlanner: no extension strategy");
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
  p.declare_choice("nearest_neighbors", "nearest-neighbour structure (both exact under the metric: DISP, see rotation_weight)", "kdtree",
                   nearest_neighbor_names());
  p.declare_integer("shortcut_attempts", "shortcuts",
                    "certified random shortcuts applied to a found path (0: the path as the tree gives it)", 0, 0,
                    1000000);
  strategy_->declare_parameters(p);
  ctx_ = std::make_unique<Context>(*this);
  result_.planner = name_;
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
}

TreePlanner::~TreePlanner() = default;

void TreePlanner::setup() {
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
  strategy_->setup(p, *context_);

  // Fresh run state.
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
  is_setup_ = true;
  result_ = PlannerResult{};
  result_.planner = name_;
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
}

void TreePlanner::clear() {
  if (is_setup_) setup();  // rebuilds the run state with the same settings
}

double TreePlanner::elapsed() const { return seconds_since(run_start_); }

Progress TreePlanner::progress() const {
  Progress p;
  p.iterations = stats_.iterations;
  p.solution_found = !solution_.empty();
  for (const Tree& t : trees_) {
    p.tree_size += t.vertices.size();
    p.memory_bytes += t.vertices.capacity() * sizeof(TreeVertex) + t.nn_to_vertex.capacity() * sizeof(std::size_t) +
                      (t.nn ? t.nn->memory_bytes() : 0);
  }
  p.work = search_work(stats_);
  return p;
}

bool TreePlanner::check_query() {
  const Se3Space& space = *context_->space;
  struct End {
    const geometry::Pose* pose;
    const char* name;
    PlannerStatus status;
  };
  for (const End& e : {End{&query_.start, "start", PlannerStatus::InvalidStart},
                       End{&query_.goal, "goal", PlannerStatus::InvalidGoal}}) {
    if (!space.satisfies_bounds(*e.pose)) {
      query_status_ = e.status;
      failure_message_ = std::string(e.name) + " position " + pose_text(*e.pose) + " is outside the position bounds";
      return false;
    }
    geometry::CollisionRequest request;
    request.first_hit_only = true;
    geometry::CollisionResult hit;
    checker_->collide(*e.pose, request, hit);
    if (hit.in_collision || hit.status == geometry::QueryStatus::Undecided) {
      query_status_ = e.status;
      std::ostringstream o;
      o << e.name << " is in collision";
      if (hit.status == geometry::QueryStatus::Undecided) o << " (backend could not decide)";
      else if (hit.by_containment) o << " (contained in obstacle " << hit.containing_obstacle << ")";
      else if (!hit.pairs.empty())
        o << " (robot triangle " << hit.pairs[0].robot_triangle << ", obstacle " << hit.pairs[0].obstacle
          << " triangle " << hit.pairs[0].obstacle_triangle << ")";
      failure_message_ = o.str();
      return false;
    }
  }
  return true;
}

std::size_t TreePlanner::add_vertex(const geometry::Pose& q, std::size_t parent, VertexTag tag) {
  Tree& t = active();
  TreeVertex v;
  v.pose = q;
  v.parent = parent == kNoVertex ? -1 : static_cast<std::int64_t>(parent);
  v.tag = tag;
  v.time = elapsed();
  const std::size_t id = t.vertices.size();
  if (tag != VertexTag::Start && tag != VertexTag::Goal) {
    if (mode_ == TreeMode::Single) {
      if (same_pose(q, query_.goal)) {
        v.tag = VertexTag::Goal;
        pending_joins_.push_back({id, kNoVertex});
      }
    } else {
      // Reaching the other tree: the connect step's target, or its root (a
      // goal-biased sample).
      const Tree& other = trees_[1 - active_];
      std::size_t peer = kNoVertex;
      if (connect_target_ != nullptr && same_pose(q, *connect_target_)) peer = connect_peer_;
      else if (!other.vertices.empty() && same_pose(q, other.vertices[0].pose)) peer = 0;
      if (peer != kNoVertex) pending_joins_.push_back(active_ == 0 ? Join{id, peer} : Join{peer, id});
    }
  }
  if (background_) {
    // The order and its edge lengths only serve the background certifier.
    t.order.added(v.parent, parent == kNoVertex ? 0.0 : context_->space->distance(t.vertices[parent].pose, q));
  }
  t.vertices.push_back(v);
  t.nn->add(q);
  t.nn_to_vertex.push_back(id);
  feed_background();
  return id;
}

void TreePlanner::feed_background() {
  // Only a few motions ahead of the worker: the order is decided as late as
  // possible, when the frontier it follows is known.
  constexpr std::size_t kLookahead = 8;
  if (!background_) return;
  const int trees = mode_ == TreeMode::Bidirectional ? 2 : 1;
  while (background_->backlog() < kLookahead) {
    std::optional<std::size_t> child;
    int t = 0;
    for (int k = 0; k < trees && !child; ++k) {
      t = (feed_turn_ + k) % trees;
      child = trees_[t].order.next(trees_[t].vertices);
    }
    if (!child) return;
    feed_turn_ = (t + 1) % trees;
    const std::vector<TreeVertex>& vs = trees_[t].vertices;
    background_->submit(edge_key(t, *child), vs[static_cast<std::size_t>(vs[*child].parent)].pose, vs[*child].pose);
  }
}

Neighbor TreePlanner::nearest(const geometry::Pose& q) {
  return query_nearest([&](const NearestNeighbors& nn) { return nn.nearest(q); });
}

void TreePlanner::prune(int tree, std::size_t vertex) {
  std::vector<TreeVertex>& vs = trees_[tree].vertices;
  vs[vertex].pruned = true;
  // Parents precede children, so one forward pass marks the whole subtree.
  for (std::size_t i = vertex + 1; i < vs.size(); ++i) {
    const auto parent = vs[i].parent;
    if (parent >= 0 && vs[static_cast<std::size_t>(parent)].pruned) vs[i].pruned = true;
  }
  rebuild_nearest(trees_[tree]);
}

void TreePlanner::rebuild_nearest(Tree& tree) {
  tree.nn->clear();
  tree.nn_to_vertex.clear();
  for (std::size_t i = 0; i < tree.vertices.size(); ++i)
    if (!tree.vertices[i].pruned) {
      tree.nn->add(tree.vertices[i].pose);
      tree.nn_to_vertex.push_back(i);
    }
}

std::vector<std::size_t> TreePlanner::chain_to(int tree, std::size_t vertex) const {
  std::vector<std::size_t> chain;
  const std::vector<TreeVertex>& vs = trees_[tree].vertices;
  for (std::int64_t v = static_cast<std::int64_t>(vertex); v >= 0; v = vs[static_cast<std::size_t>(v)].parent)
    chain.push_back(static_cast<std::size_t>(v));
  std::reverse(chain.begin(), chain.end());
  return chain;
}

TreePlanner::JoinOutcome TreePlanner::try_join(const Join& join) {
  // The path: start-tree root -> join vertex, then (bidirectional) back down
  // the goal tree to its root. Edges in path order; a motion is certified in
  // either direction, so goal-tree edges are checked parent -> child.
  struct Edge {
    int tree;
    std::size_t parent, child;
  };
  std::vector<Edge> edges;
  std::vector<geometry::Pose> poses;
  const std::vector<std::size_t> a = chain_to(0, join.start_vertex);
  for (std::size_t i = 0; i < a.size(); ++i) {
    poses.push_back(trees_[0].vertices[a[i]].pose);
    if (i > 0) edges.push_back({0, a[i - 1], a[i]});
  }
  if (join.goal_vertex != kNoVertex) {
    const std::vector<std::size_t> b = chain_to(1, join.goal_vertex);
    for (std::size_t i = b.size(); i-- > 1;) {
      poses.push_back(trees_[1].vertices[b[i - 1]].pose);
      edges.push_back({1, b[i - 1], b[i]});
    }
  }
  const auto t0 = Clock::now();
  Progress progress_now = progress();
  progress_now.certifying = true;
  // Said once before the first check (a short certification has none); a
  // stop it asks for is seen at the next check.
  if (termination_ != nullptr) (void)(*termination_)(progress_now);
  // The edges not certified yet: the background certifier's finished
  // answers are taken (up to the first that fails), the rest certified
  // here in path order on both cores.
  std::vector<std::optional<Certification>> ready(edges.size());
  std::vector<std::size_t> todo;
  std::vector<std::pair<geometry::Pose, geometry::Pose>> motions;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const Edge& e = edges[k];
    if (trees_[e.tree].vertices[e.child].certified) continue;
    if (background_) ready[k] = background_->take(edge_key(e.tree, e.child));
    if (ready[k]) {
      if (ready[k]->outcome != CertificationOutcome::Certified) break;
      continue;
    }
    todo.push_back(k);
    motions.emplace_back(trees_[e.tree].vertices[e.parent].pose, trees_[e.tree].vertices[e.child].pose);
  }
  // The background worker waits meanwhile: on a busy core its slices (nice
  // or not, a few ms each) would stall the path's own certification.
  if (background_ && !motions.empty()) background_->pause();
  const std::vector<Certification> found = local_->certify_in_order(motions, termination_, &progress_now);
  if (background_ && !motions.empty()) background_->resume();
  feed_background();
  std::size_t next_found = 0;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const Edge& e = edges[k];
    TreeVertex& child = trees_[e.tree].vertices[e.child];
    if (child.certified) continue;
    if (ready[k]) {
      local_->record(*ready[k]);
      ++stats_.background_certified_segments;
    } else if (next_found >= found.size() || todo[next_found] != k) {
      throw std::logic_error("TreePlanner::try_join: a path edge without an answer");
    }
    const Certification& c = ready[k] ? *ready[k] : found[next_found++];
    if (c.outcome == CertificationOutcome::Certified) {
      child.certified = true;
      ++stats_.certified_segments;
      continue;
    }
    stats_.certification_time += seconds_since(t0);
    failed_path_ = poses;
    std::ostringstream o;
    o << "segment " << k + 1 << " of " << edges.size() << " (" << (e.tree == 1 ? "goal-tree " : "") << "vertex "
      << e.parent << " -> " << e.child << ") "
      << (c.outcome == CertificationOutcome::Collision ? "collides" : "is not certified") << ": " << c.reason;
    failure_message_ = o.str();
    if (c.unsupported) {
      // No motion can be certified with this backend: keep the tree, stop.
      ++stats_.uncertified_segments;
      cannot_certify_ = true;
      return JoinOutcome::Refuted;
    }
    if (c.interrupted) {
      // Out of time: keep the edge; a later solve() checks this join again.
      pending_joins_.insert(pending_joins_.begin(), join);
      return JoinOutcome::Interrupted;
    }
    if (c.outcome == CertificationOutcome::Collision) ++stats_.refuted_segments;
    else ++stats_.uncertified_segments;
    prune(e.tree, e.child);
    return JoinOutcome::Refuted;
  }
  stats_.certification_time += seconds_since(t0);
  if (shortcut_attempts_ > 0) {
    const auto t1 = Clock::now();
    ShortcutStats st;
    poses = shortcut_path(std::move(poses), *local_, *rng_, shortcut_attempts_, &st, termination_, &progress_now);
    stats_.shortcut_time += seconds_since(t1);
    stats_.shortcut_attempts += st.attempts;
    stats_.shortcuts_accepted += st.accepted;
  }
  solution_ = poses;
  return JoinOutcome::Solved;
}

void TreePlanner::connect_step(std::size_t new_vertex) {
  const int grown = active_;
  const geometry::Pose target = trees_[grown].vertices[new_vertex].pose;  // a copy: the vector may grow
  active_ = 1 - grown;
  connect_target_ = &target;
  connect_peer_ = new_vertex;
  strategy_->extend(target, false, *ctx_);
  connect_target_ = nullptr;
  active_ = grown;
}
PlannerStatus TreePlanner::solve(const Termination& termination) {
  if (!is_setup_) setup();
  const auto t0 = Clock::now();
  if (!started_) {
    started_ = true;
    run_start_ = t0;
    if (!check_query()) {
      invalid_query_ = true;
    } else {
      active_ = 0;
      add_vertex(query_.start, kNoVertex, VertexTag::Start);
      if (mode_ == TreeMode::Bidirectional) {
        active_ = 1;
        add_vertex(query_.goal, kNoVertex, VertexTag::Goal);
        active_ = 0;
      }
      if (same_pose(query_.start, query_.goal)) solution_ = {query_.start};
    }
  }
  if (invalid_query_) {
    publish(query_status_, StopReason::None);
    return query_status_;
  }
  StopReason reason = StopReason::None;
  termination_ = &termination;
  local_->set_interrupt([this] { return termination_ != nullptr && (*termination_)(progress()); });
  if (background_) background_->resume();
  while (solution_.empty() && !cannot_certify_) {
    const Progress now = progress();
    if (termination(now)) {
      reason = termination.reason(now);
      break;
    }
    ++stats_.iterations;
    // The trees alternate (bidirectional mode), start tree first.
    active_ = mode_ == TreeMode::Bidirectional && stats_.iterations % 2 == 0 ? 1 : 0;
    // Always draw the bias coin, then the sample: a fixed sequence per seed.
    const bool goal_sample = rng_->bernoulli(goal_bias_);
    const geometry::Pose& target = mode_ == TreeMode::Single ? query_.goal : trees_[1 - active_].vertices[0].pose;
    const geometry::Pose q_r = goal_sample ? target : context_->space->sample_uniform(*rng_);
    const std::size_t before = active().vertices.size();
    strategy_->extend(q_r, goal_sample, *ctx_);
    if (mode_ == TreeMode::Bidirectional && pending_joins_.empty() && active().vertices.size() > before &&
        !ctx_->should_stop())
      connect_step(active().vertices.size() - 1);
    active_ = 0;
    while (!pending_joins_.empty() && solution_.empty() && !cannot_certify_) {
      const Join j = pending_joins_.front();
      pending_joins_.erase(pending_joins_.begin());
      if (trees_[0].vertices[j.start_vertex].pruned ||
          (j.goal_vertex != kNoVertex && trees_[1].vertices[j.goal_vertex].pruned))
        continue;
      if (try_join(j) == JoinOutcome::Interrupted) break;
    }
  }
  termination_ = nullptr;
  local_->set_interrupt({});
  if (background_) {
    background_->pause();  // no CPU between solve() calls
    stats_.background_certification_time = background_->busy_seconds();
  }
  stats_.total_time += seconds_since(t0);
  PlannerStatus status;
  if (!solution_.empty()) {
    status = PlannerStatus::ExactSolution;
    if (reason == StopReason::None) reason = StopReason::Solution;
  } else if (!failed_path_.empty()) {
    status = PlannerStatus::SolvedNotCertified;
  } else if (reason == StopReason::Memory) {
    status = PlannerStatus::MemoryLimit;
  } else {
    status = PlannerStatus::Timeout;
  }
  publish(status, reason);
  return status;
}

void TreePlanner::publish(PlannerStatus status, StopReason reason) {
  result_.planner = name_;
  result_.status = status;
  result_.stop_reason = reason;
  result_.path_certified = status == PlannerStatus::ExactSolution;
  result_.path = status == PlannerStatus::ExactSolution ? solution_
                 : status == PlannerStatus::SolvedNotCertified ? failed_path_
                                                               : std::vector<geometry::Pose>{};
  // The start tree, then the goal tree with its parents offset.
  result_.tree = trees_[0].vertices;
  const auto offset = static_cast<std::int64_t>(trees_[0].vertices.size());
  for (TreeVertex v : trees_[1].vertices) {
    if (v.parent >= 0) v.parent += offset;
    result_.tree.push_back(v);
  }
  result_.stats = stats_;
  result_.stats.tree_size = result_.tree.size();
  result_.stats.memory_bytes = progress().memory_bytes;
  double length = 0;
  for (std::size_t i = 1; i < result_.path.size(); ++i)
    length += context_->space->distance(result_.path[i - 1], result_.path[i]);
  result_.stats.path_length = length;
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
  switch (status) {
    case PlannerStatus::ExactSolution: result_.message = "path found and certified"; break;
    case PlannerStatus::SolvedNotCertified:
    case PlannerStatus::InvalidStart:
    case PlannerStatus::InvalidGoal: result_.message = failure_message_; break;
    default: result_.message = "no path yet (" + to_string(reason) + ")"; break;
  }
}

}  // namespace rrrt::planning

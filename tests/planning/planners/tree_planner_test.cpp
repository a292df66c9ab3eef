#include "planning/planner_factory.h"
#include "planning/planners/basic_rrt.h"
#include "planning/planners/ranged_rrt.h"

#include "../same_tree.h"
#include "../toy_backend.h"
#include "geometry/input_error.h"

#include <gtest/gtest.h>

namespace {

using namespace rrrt::planning;
using rrrt::geometry::Bounds3;
using rrrt::geometry::Pose;
using rrrt::test::Box;
using rrrt::test::expect_same_tree;
using rrrt::test::ToyBackend;
using V = Eigen::Vector3d;

// A wall at x in [-0.25, 0.25] across the box [-4, 4]^3 with one square hole
// (y in [1.5, 3.5], z in [-1, 1]); the ball (r = 0.5) starts and ends at
// y = -2, so the straight line is blocked.
std::vector<Box> wall_with_hole() {
  return {Box{V(-0.25, -4, -4), V(0.25, 1.5, 4)}, Box{V(-0.25, 3.5, -4), V(0.25, 4, 4)},
          Box{V(-0.25, 1.5, 1), V(0.25, 3.5, 4)}, Box{V(-0.25, 1.5, -4), V(0.25, 3.5, -1)}};
}

Bounds3 box4() {
  Bounds3 b;
  b.min = V(-4, -4, -4);
  b.max = V(4, 4, 4);
  return b;
}

std::shared_ptr<const PlanningContext> context_for(std::shared_ptr<ToyBackend> backend) {
  auto ctx = std::make_shared<PlanningContext>();
  ctx->space = std::make_shared<const Se3Space>(box4(), backend->metric());
  ctx->backend = backend;
  return ctx;
}

Pose at(double x, double y, double z = 0) { return Pose(V(x, y, z), Eigen::Quaterniond::Identity()); }

PlanningQuery query() { return {at(-3, -2), at(3, -2)}; }

bool same(const Pose& a, const Pose& b) {
  return a.translation == b.translation && a.rotation.coeffs() == b.rotation.coeffs();
}

// Every live edge passes the discrete check again, every path segment certifies.
void expect_valid(const PlannerResult& r, const PlanningContext& ctx) {
  PlannerStatistics stats;
  MeteredBackend meter(*ctx.backend, stats);
  LocalPlannerSettings s;
  s.resolution = 0.08;
  s.contact_tolerance = 1e-4;
  LocalPlanner lp(*ctx.space, meter, meter, s, stats);
  for (const auto& v : r.tree) {
    if (v.parent < 0 || v.pruned) continue;
    EXPECT_TRUE(lp.is_valid(v.pose));
    EXPECT_TRUE(lp.check_motion(r.tree[static_cast<std::size_t>(v.parent)].pose, v.pose));
  }
  ASSERT_GE(r.path.size(), 2u);
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const Certification c = lp.certify(r.path[i - 1], r.path[i]);
    EXPECT_EQ(c.outcome, CertificationOutcome::Certified) << "segment " << i << ": " << c.reason;
  }
}

TEST(BasicRrt, SolvesATinySceneWithCertifiedPathAndSameSeedSameTree) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  const auto ctx = context_for(backend);
  BasicRrt a(ctx, query(), 7), b(ctx, query(), 7), c(ctx, query(), 8);
  const Termination budget = Termination::iterations(20000) || Termination::time_limit(60);
  ASSERT_EQ(a.solve(budget), PlannerStatus::CertifiedSolution) << a.result().message;
  ASSERT_EQ(b.solve(budget), PlannerStatus::CertifiedSolution);
  c.solve(budget);
  const PlannerResult& ra = a.result();
  EXPECT_TRUE(ra.path_certified);
  EXPECT_TRUE(same(ra.path.front(), query().start));
  EXPECT_TRUE(same(ra.path.back(), query().goal));
  EXPECT_EQ(ra.tree.front().tag, VertexTag::Start);
  EXPECT_EQ(ra.stop_reason, StopReason::Solution);
  expect_valid(ra, *ctx);
  // The path goes through the hole.
  bool through_hole = false;
  for (std::size_t i = 1; i < ra.path.size(); ++i)
    if ((ra.path[i - 1].translation.x() < 0) != (ra.path[i].translation.x() < 0)) {
      const double s = -ra.path[i - 1].translation.x() / (ra.path[i].translation.x() - ra.path[i - 1].translation.x());
      const V p = ra.path[i - 1].translation + s * (ra.path[i].translation - ra.path[i - 1].translation);
      through_hole = through_hole || (p.y() > 1.5 && p.y() < 3.5 && std::abs(p.z()) < 1);
    }
  EXPECT_TRUE(through_hole);
  // Same seed, same tree (poses, parents, tags; times differ).
  const PlannerResult& rb = b.result();
  ASSERT_EQ(ra.tree.size(), rb.tree.size());
  for (std::size_t i = 0; i < ra.tree.size(); ++i) {
    EXPECT_TRUE(same(ra.tree[i].pose, rb.tree[i].pose)) << i;
    EXPECT_EQ(ra.tree[i].parent, rb.tree[i].parent);
    EXPECT_EQ(ra.tree[i].tag, rb.tree[i].tag);
  }
  ASSERT_EQ(ra.path.size(), rb.path.size());
  EXPECT_EQ(ra.stats.path_length, rb.stats.path_length);
  EXPECT_EQ(ra.stats.collision_count, rb.stats.collision_count);
  // Another seed, another tree.
  bool differs = c.result().tree.size() != ra.tree.size();
  for (std::size_t i = 0; !differs && i < ra.tree.size(); ++i)
    differs = !same(ra.tree[i].pose, c.result().tree[i].pose);
  EXPECT_TRUE(differs);
  // Statistics and settings are filled in.
  EXPECT_EQ(ra.seed, 7u);
  EXPECT_EQ(ra.stats.tree_size, ra.tree.size());
  EXPECT_GT(ra.stats.collision_count, 0u);
  EXPECT_GT(ra.stats.linking_count, 0u);
  EXPECT_GT(ra.stats.clearance_count, 0u);  // certification queries
  EXPECT_GT(ra.stats.path_length, 6.0);
  bool has_resolution = false;
  for (const auto& s : ra.settings)
    if (s.name == "resolution") {
      has_resolution = true;
      EXPECT_EQ(s.value, "0.08");
      EXPECT_NE(s.note.find("auto"), std::string::npos);
    }
  EXPECT_TRUE(has_resolution);
  // Contact configurations appear (extensions toward samples behind the wall).
  bool has_contact = false;
  for (const auto& v : ra.tree) has_contact = has_contact || v.tag == VertexTag::Contact;
  EXPECT_TRUE(has_contact);
}

TEST(BidirectionalRrt, JoinsTheTreesThroughTheHole) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  const auto ctx = context_for(backend);
  const auto a = make_planner("birrt", ctx, query(), 7), b = make_planner("birrt", ctx, query(), 7);
  const Termination budget = Termination::iterations(20000) || Termination::time_limit(60);
  ASSERT_EQ(a->solve(budget), PlannerStatus::CertifiedSolution) << a->result().message;
  ASSERT_EQ(b->solve(budget), PlannerStatus::CertifiedSolution);
  const PlannerResult& r = a->result();
  EXPECT_TRUE(same(r.path.front(), query().start));
  EXPECT_TRUE(same(r.path.back(), query().goal));
  expect_valid(r, *ctx);  // the goal tree's edges too: their parents are offset into one list
  std::size_t goal_tree = 0;
  for (const auto& v : r.tree) goal_tree += v.parent < 0 && v.tag == VertexTag::Goal ? 1 : 0;
  EXPECT_EQ(goal_tree, 1u);
  ASSERT_EQ(r.tree.size(), b->result().tree.size());
  for (std::size_t i = 0; i < r.tree.size(); ++i) EXPECT_TRUE(same(r.tree[i].pose, b->result().tree[i].pose)) << i;
}

TEST(BasicRrt, BudgetEndsWithTimeoutOrMemoryLimitAndResumes) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  const auto ctx = context_for(backend);
  BasicRrt p(ctx, query(), 3);
  EXPECT_EQ(p.solve(Termination::iterations(5)), PlannerStatus::Timeout);
  EXPECT_EQ(p.result().stop_reason, StopReason::Iterations);
  EXPECT_TRUE(p.result().path.empty());
  const std::size_t n = p.result().tree.size();
  EXPECT_EQ(p.solve(Termination::iterations(10)), PlannerStatus::Timeout);  // resumes: 5 more
  EXPECT_EQ(p.result().stats.iterations, 10u);
  EXPECT_GE(p.result().tree.size(), n);
  EXPECT_EQ(p.solve(Termination::memory_limit(1)), PlannerStatus::MemoryLimit);
  p.clear();
  EXPECT_EQ(p.result().tree.size(), 0u);
  EXPECT_EQ(p.solve(Termination::iterations(5)), PlannerStatus::Timeout);
  EXPECT_EQ(p.result().stats.iterations, 5u);
}

TEST(BasicRrt, WithoutCertificationItNeverClaimsASolution) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  backend->set_distance_supported(false);
  const auto ctx = context_for(backend);
  BasicRrt p(ctx, query(), 7);
  const PlannerStatus s = p.solve(Termination::iterations(3000));
  EXPECT_EQ(s, PlannerStatus::SolvedNotCertified);
  EXPECT_FALSE(p.result().path_certified);
  EXPECT_FALSE(p.result().path.empty());
  EXPECT_NE(p.result().message.find("not certified"), std::string::npos) << p.result().message;
  EXPECT_GT(p.result().stats.uncertified_segments, 0u);
  EXPECT_FALSE(solved(s));
}

TEST(BasicRrt, CoarseResolutionEdgesThroughThinPlatesAreRepaired) {
  // Thin plates that a resolution of 2 steps over: edges through them pass
  // the discrete check; certification must refute them, and whatever path is
  // finally reported is certified.
  std::vector<Box> boxes = wall_with_hole();
  for (int i = -2; i <= 2; ++i) boxes.push_back(Box{V(-2, i * 1.5 - 0.01, -4), V(-1.5, i * 1.5 + 0.01, 4)});
  auto backend = std::make_shared<ToyBackend>(0.3, boxes);
  const auto ctx = context_for(backend);
  BasicRrt p(ctx, query(), 11);
  p.parameters().set("resolution", "2");
  const PlannerStatus s = p.solve(Termination::iterations(20000));
  // Fixed seed: the run meets edges through plates and repairs them.
  EXPECT_GT(p.result().stats.refuted_segments, 0u);
  bool pruned = false;
  for (const auto& v : p.result().tree) pruned = pruned || v.pruned;
  EXPECT_TRUE(pruned);
  ASSERT_EQ(s, PlannerStatus::CertifiedSolution);
  {
    EXPECT_TRUE(p.result().path_certified);
    PlannerStatistics stats;
    MeteredBackend meter(*backend, stats);
    LocalPlanner lp(*ctx->space, meter, meter, LocalPlannerSettings{}, stats);
    for (std::size_t i = 1; i < p.result().path.size(); ++i)
      EXPECT_EQ(lp.certify(p.result().path[i - 1], p.result().path[i]).outcome, CertificationOutcome::Certified);
  }
}

TEST(TreePlanner, BackgroundCertificationChangesNothingButTheTime) {
  // The thin plates' scene: edges through them are refuted and pruned, so
  // the background certifier's failing answers are taken too.
  std::vector<Box> boxes = wall_with_hole();
  for (int i = -2; i <= 2; ++i) boxes.push_back(Box{V(-2, i * 1.5 - 0.01, -4), V(-1.5, i * 1.5 + 0.01, 4)});
  auto backend = std::make_shared<ToyBackend>(0.3, boxes);
  const auto ctx = context_for(backend);
  for (const char* planner : {"rrt", "birrt"}) {
    SCOPED_TRACE(planner);
    const auto on = make_planner(planner, ctx, query(), 11), off = make_planner(planner, ctx, query(), 11);
    on->parameters().set("resolution", "2");
    off->parameters().set("resolution", "2");
    off->parameters().set("certify_background", "false");
    const Termination budget = Termination::iterations(20000);
    ASSERT_EQ(on->solve(budget), PlannerStatus::CertifiedSolution) << on->result().message;
    ASSERT_EQ(off->solve(budget), PlannerStatus::CertifiedSolution) << off->result().message;
    const PlannerResult &a = on->result(), &b = off->result();
    ASSERT_EQ(a.tree.size(), b.tree.size());
    for (std::size_t i = 0; i < a.tree.size(); ++i) {
      EXPECT_TRUE(same(a.tree[i].pose, b.tree[i].pose)) << i;
      EXPECT_EQ(a.tree[i].pruned, b.tree[i].pruned) << i;
    }
    ASSERT_EQ(a.path.size(), b.path.size());
    for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_TRUE(same(a.path[i], b.path[i])) << i;
    EXPECT_EQ(a.stats.certified_segments, b.stats.certified_segments);
    EXPECT_EQ(a.stats.refuted_segments, b.stats.refuted_segments);
    EXPECT_EQ(a.stats.clearance_count, b.stats.clearance_count);
    EXPECT_LE(a.stats.background_certified_segments, a.stats.certified_segments + a.stats.refuted_segments);
    EXPECT_EQ(b.stats.background_certified_segments, 0u);
    EXPECT_EQ(b.stats.background_certification_time, 0.0);
  }
}

TEST(BidirectionalRrt, ExtendStopLastValidKeepsContactVerticesAResolutionOut) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  const auto ctx = context_for(backend);
  const auto contact = make_planner("birrt", ctx, query(), 4), last_valid = make_planner("birrt", ctx, query(), 4);
  EXPECT_EQ(contact->parameters().text("extend_stop"), "contact");  // the paper's q_c stays the default
  last_valid->parameters().set("extend_stop", "last_valid");
  for (Planner* p : {contact.get(), last_valid.get()}) {
    p->parameters().set("resolution", "0.05");
    ASSERT_EQ(p->solve(Termination::iterations(20000)), PlannerStatus::CertifiedSolution) << p->result().message;
    expect_valid(p->result(), *ctx);
  }
  // Contact vertices: within contact_tolerance (1% of the resolution) of an
  // obstacle with the bisection; with last_valid up to a resolution away,
  // about half of one on average.
  auto contact_gaps = [&](const PlannerResult& r) {
    double largest = 0, sum = 0;
    int n = 0;
    for (const TreeVertex& v : r.tree)
      if (v.tag == VertexTag::Contact) {
        rrrt::geometry::DistanceResult d;
        backend->distance(v.pose, rrrt::geometry::DistanceRequest{}, d);
        largest = std::max(largest, d.distance);
        sum += d.distance;
        ++n;
      }
    EXPECT_GT(n, 0);
    return std::make_pair(largest, sum / std::max(n, 1));
  };
  EXPECT_LE(contact_gaps(contact->result()).first, 0.05 * 0.01 * 1.01);
  const auto [last_valid_largest, last_valid_mean] = contact_gaps(last_valid->result());
  EXPECT_LE(last_valid_largest, 0.05 * 1.01);
  EXPECT_GT(last_valid_mean, 0.05 * 0.2);
  EXPECT_THROW(last_valid->parameters().set("extend_stop", "halfway"), rrrt::InputError);
}

// ranged-rrt: OMPL's RRT on the bounds. Steps of at most 4% of the bounds
// (0.32 here) measured with the robot shrunk to 2%, so a step may turn the
// robot far more than 0.32 of DISP; a motion that fails adds nothing (no
// contact vertex); same seed, same tree.
TEST(RangedRrt, StepsAreBoundedInTheShrunkMetricAndAllOrNothing) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  const auto ctx = context_for(backend);
  const auto p = make_planner("ranged-rrt", ctx, query(), 3), again = make_planner("ranged-rrt", ctx, query(), 3);
  EXPECT_DOUBLE_EQ(p->parameters().real("range"), 0.04 * 8);
  EXPECT_DOUBLE_EQ(p->parameters().real("resolution"), 0.02 * 8);
  EXPECT_EQ(p->parameters().text("rotation_weight"), "0.02");
  EXPECT_EQ(p->parameters().text("extend_stop"), "reached");
  EXPECT_EQ(make_planner("rrt", ctx, query(), 3)->parameters().text("rotation_weight"), "1");
  for (Planner* q : {p.get(), again.get()})
    ASSERT_EQ(q->solve(Termination::iterations(200000)), PlannerStatus::CertifiedSolution) << q->result().message;
  const PlannerResult& r = p->result();
  expect_valid(r, *ctx);
  expect_same_tree(r, again->result());
  std::vector<V> shrunk = ctx->space->metric().hull_vertices();
  for (V& v : shrunk) v *= 0.02;
  const auto search = rrrt::geometry::DispMetric::from_points(shrunk);
  double longest_disp = 0;
  for (const TreeVertex& v : r.tree) {
    EXPECT_NE(v.tag, VertexTag::Contact);
    if (v.parent < 0) continue;
    const Pose& from = r.tree[static_cast<std::size_t>(v.parent)].pose;
    // The cut is at parameter range / d: the translation is within range, the
    // turn's chord within its arc (a factor pi/2 at most).
    EXPECT_LE((v.pose.translation - from.translation).norm(), 0.32 * (1 + 1e-9));
    EXPECT_LE(search.distance(from, v.pose), 0.32 * M_PI / 2);
    longest_disp = std::max(longest_disp, ctx->space->distance(from, v.pose));
  }
  EXPECT_GT(longest_disp, 0.5);  // turns that a DISP-bounded step of 0.32 could not make
  EXPECT_THROW(p->parameters().set("rotation_weight", "0"), rrrt::InputError);
}

TEST(BasicRrt, InvalidStartAndGoalAreNamed) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  const auto ctx = context_for(backend);
  BasicRrt in_wall(ctx, {at(0, 0), at(3, -2)}, 1);
  EXPECT_EQ(in_wall.solve(Termination::iterations(10)), PlannerStatus::InvalidStart);
  EXPECT_NE(in_wall.result().message.find("start is in collision"), std::string::npos) << in_wall.result().message;
  EXPECT_NE(in_wall.result().message.find("robot triangle"), std::string::npos);
  BasicRrt outside(ctx, {at(-3, -2), at(5, -2)}, 1);
  EXPECT_EQ(outside.solve(Termination::iterations(10)), PlannerStatus::InvalidGoal);
  EXPECT_NE(outside.result().message.find("goal position"), std::string::npos) << outside.result().message;
  EXPECT_NE(outside.result().message.find("outside the position bounds"), std::string::npos);
}

TEST(BasicRrt, StartEqualsGoalIsATrivialSolution) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  BasicRrt p(context_for(backend), {at(-3, -2), at(-3, -2)}, 1);
  EXPECT_EQ(p.solve(Termination::iterations(10)), PlannerStatus::CertifiedSolution);
  EXPECT_EQ(p.result().path.size(), 1u);
  EXPECT_EQ(p.result().stats.path_length, 0.0);
}

TEST(BasicRrt, BadParametersAndUnknownPlanner) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  const auto ctx = context_for(backend);
  BasicRrt p(ctx, query(), 1);
  EXPECT_THROW(p.parameters().set("goal_bias", "1.5"), rrrt::InputError);
  p.parameters().set("range", "0");
  EXPECT_THROW(p.setup(), rrrt::InputError);
  EXPECT_THROW(make_planner("prm*", ctx, query(), 1), rrrt::InputError);
  const auto rrt = make_planner("rrt", ctx, query(), 1);
  EXPECT_EQ(rrt->name(), "rrt");
}

// The plug-in point: a strategy that extends toward the sample from its
// three nearest vertices (not a useful planner; it shows what strategies see).
class ThreeWayExtension : public ExtensionStrategy {
 public:
  int calls = 0;
  std::string name() const override { return "three-way"; }
  void declare_parameters(ParameterSet& p) override {
    p.declare_integer("ways", "", "extensions per sample", 3, 1, 10);
  }
  void setup(ParameterSet& p, const PlanningContext&) override { ways_ = static_cast<std::size_t>(p.integer("ways")); }
  void extend(const Pose& q_r, bool, ExtensionHost& host) override {
    ++calls;
    for (const Neighbor& n : host.k_nearest(q_r, ways_)) {
      if (host.should_stop()) return;
      host.extend_from(n.id, q_r, VertexTag::FreeSample);
    }
  }

 private:
  std::size_t ways_ = 3;
};

TEST(TreePlanner, ExtensionStrategyIsAPlugIn) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  auto strategy = std::make_unique<ThreeWayExtension>();
  ThreeWayExtension* seen = strategy.get();
  TreePlanner p("three-way-rrt", context_for(backend), query(), std::move(strategy), 5);
  EXPECT_TRUE(p.parameters().has("ways"));
  EXPECT_EQ(p.solve(Termination::iterations(20000)), PlannerStatus::CertifiedSolution) << p.result().message;
  EXPECT_EQ(static_cast<std::uint64_t>(seen->calls), p.result().stats.iterations);
  EXPECT_EQ(p.name(), "three-way-rrt");
}

}  // namespace

namespace {

TEST(BasicRrt, ShortcuttingKeepsThePathCertifiedAndNoLonger) {
  auto backend = std::make_shared<ToyBackend>(0.5, wall_with_hole());
  const auto ctx = context_for(backend);
  BasicRrt plain(ctx, query(), 21), shortened(ctx, query(), 21);
  shortened.parameters().set("shortcut_attempts", "50");
  ASSERT_EQ(plain.solve(Termination::iterations(20000)), PlannerStatus::CertifiedSolution);
  ASSERT_EQ(shortened.solve(Termination::iterations(20000)), PlannerStatus::CertifiedSolution);
  const PlannerResult& r = shortened.result();
  EXPECT_LE(r.stats.path_length, plain.result().stats.path_length);
  EXPECT_LE(r.path.size(), plain.result().path.size());
  EXPECT_LE(r.stats.shortcut_attempts, 50u);
  EXPECT_GT(r.stats.shortcuts_accepted, 0u);
  expect_valid(r, *ctx);
}

}  // namespace

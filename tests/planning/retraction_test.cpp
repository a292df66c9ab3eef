// The retraction step and RRRT on hand-built scenes, with the exact backend.
#include "planning/retraction.h"
#include "planning/planner_factory.h"
#include "planning/portfolio_planner.h"
#include "planning/rrrt_planner.h"

#include "geometry/collision_backend.h"
#include "geometry/input_error.h"
#include "same_tree.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <map>

namespace {

using namespace rrrt::planning;
using rrrt::geometry::Bounds3;
using rrrt::geometry::Pose;
using rrrt::geometry::Scene;
using rrrt::test::box_mesh;
using V = Eigen::Vector3d;

Pose at(double x, double y, double z) { return Pose(V(x, y, z), Eigen::Quaterniond::Identity()); }

Bounds3 bounds(double h) {
  Bounds3 b;
  b.min = V(-h, -h, -h);
  b.max = V(h, h, h);
  return b;
}

/// A unit cube robot (body frame centred) over the given obstacle boxes.
struct Fixture {
  explicit Fixture(const std::vector<std::pair<V, V>>& boxes, double half_extent = 5) {
    Scene scene;
    scene.robot = box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
    for (const auto& [lo, hi] : boxes) scene.obstacles.push_back(box_mesh(lo, hi));
    backend = rrrt::geometry::make_collision_backend("cgal", scene);
    metric = std::make_shared<const rrrt::geometry::DispMetric>(scene.robot);
    space = std::make_shared<const Se3Space>(bounds(half_extent), metric);
    meter = std::make_unique<MeteredBackend>(*backend, stats);
    LocalPlannerSettings s;
    s.resolution = 0.02;
    s.contact_tolerance = 1e-4;
    local = std::make_unique<LocalPlanner>(*space, *meter, *meter, s, stats);
  }

  RetractionOutcome retract(const Pose& q_r, const Pose& q_n, CandidateStrategy strategy, int iterations) {
    RetractionSettings s;
    s.max_iterations = iterations;
    s.contact_eps = 0.02;
    s.trust_region = 0.3;
    s.margin = 1e-4;
    s.strategy = strategy;
    Rng rng(11);
    return Retraction(s).optimize(q_r, q_n, *local, *meter, *metric, rng, nullptr);
  }

  void expect_valid_sequence(const RetractionOutcome& out, const Pose& q_r) {
    double previous = metric->distance(out.sequence.empty() ? q_r : out.sequence.front().pose, q_r) + 1;
    for (const auto& q : out.sequence) {
      EXPECT_FALSE(backend->in_collision(q.pose));
      EXPECT_EQ(q.disp_to_target, metric->distance(q.pose, q_r));
      EXPECT_LT(q.disp_to_target, previous);  // strictly decreasing
      previous = q.disp_to_target;
    }
  }

  PlannerStatistics stats;
  std::unique_ptr<rrrt::geometry::CollisionBackend> backend;
  std::shared_ptr<const rrrt::geometry::DispMetric> metric;
  std::shared_ptr<const Se3Space> space;
  std::unique_ptr<MeteredBackend> meter;
  std::unique_ptr<LocalPlanner> local;
};

class RetractionStrategies : public ::testing::TestWithParam<CandidateStrategy> {};

// A cube pushed 0.2 into a slab (top face z = 0): the generalized
// penetration depth under DISP is the translational depth 0.2.
TEST_P(RetractionStrategies, CubeInSlabConvergesToTheTranslationalDepth) {
  Fixture f({{V(-4, -4, -1), V(4, 4, 0)}});
  const Pose q_r = at(0.3, 0.1, 0.3);  // bottom at z = -0.2
  ASSERT_TRUE(f.backend->in_collision(q_r));
  const Pose guess = at(0.3, 0.1, 1.5);
  const RetractionOutcome out = f.retract(q_r, guess, GetParam(), 50);
  ASSERT_FALSE(out.sequence.empty());
  f.expect_valid_sequence(out, q_r);
  EXPECT_FALSE(out.reached_target);
  const double pd = out.sequence.back().disp_to_target;
  EXPECT_GE(pd, 0.2 - 1e-12);  // never below the true depth: the configuration is free
  EXPECT_LT(pd, 0.2 + 5e-3);
  EXPECT_GT(f.stats.contact_count, 0u);
}

// A slot 1.1 wide (x in [-0.55, 0.55], below z = 0) and a sample inside it
// that overlaps the right wall by 0.05: the retraction slides the cube down
// into the slot, ending within the overlap of the sample.
TEST_P(RetractionStrategies, SlidesIntoANarrowSlot) {
  Fixture f({{V(-3, -3, -3), V(-0.55, 3, 0)}, {V(0.55, -3, -3), V(3, 3, 0)}});
  const Pose q_r = at(0.1, 0, -1.5);
  ASSERT_TRUE(f.backend->in_collision(q_r));
  const RetractionOutcome out = f.retract(q_r, at(0, 0, 1.5), GetParam(), 30);
  ASSERT_FALSE(out.sequence.empty());
  f.expect_valid_sequence(out, q_r);
  int inside = 0;
  for (const auto& q : out.sequence) inside += q.pose.translation.z() + 0.5 < 0 ? 1 : 0;  // bottom below the slot top
  EXPECT_GE(inside, 2);
  EXPECT_LT(out.sequence.back().disp_to_target, 0.05 + 0.05);
}

INSTANTIATE_TEST_SUITE_P(Strategies, RetractionStrategies,
                         ::testing::Values(CandidateStrategy::RandomProjection, CandidateStrategy::QuadraticProjection));

TEST(Retraction, FreeReachableTargetEndsTheSequence) {
  Fixture f({{V(-4, -4, -1), V(4, 4, 0)}});
  const RetractionOutcome out = f.retract(at(1, 1, 2), at(0, 0, 2), CandidateStrategy::RandomProjection, 5);
  ASSERT_EQ(out.sequence.size(), 1u);
  EXPECT_TRUE(out.reached_target);
  EXPECT_EQ(out.sequence.front().disp_to_target, 0.0);
}

// A wall with a slot barely wider than the cube (clearance 0.15 a side).
std::shared_ptr<const PlanningContext> slot_context() {
  const std::vector<std::pair<V, V>> wall = {{V(-0.25, -5, -5), V(0.25, -0.65, 5)},
                                             {V(-0.25, 0.65, -5), V(0.25, 5, 5)},
                                             {V(-0.25, -0.65, 0.65), V(0.25, 0.65, 5)},
                                             {V(-0.25, -0.65, -5), V(0.25, 0.65, -0.65)}};
  Fixture f(wall);
  auto ctx = std::make_shared<PlanningContext>();
  ctx->space = f.space;
  ctx->backend = std::shared_ptr<const rrrt::geometry::CollisionBackend>(std::move(f.backend));
  return ctx;
}

using rrrt::test::expect_same_tree;

// RRRT solves the slot from a fixed seed with a certified path, and the
// same seed gives the same tree.
TEST(Rrrt, SolvesANarrowSlotWithCertifiedPathAndSameSeedSameTree) {
  const auto ctx = slot_context();
  const PlanningQuery query{at(-3, 2, 1), at(3, -2, -1)};
  const Termination budget = Termination::iterations(3000) || Termination::time_limit(120);
  Rrrt a(ctx, query, 5), b(ctx, query, 5);
  ASSERT_EQ(a.solve(budget), PlannerStatus::ExactSolution) << a.result().message;
  ASSERT_EQ(b.solve(budget), PlannerStatus::ExactSolution);
  const PlannerResult& ra = a.result();
  EXPECT_TRUE(ra.path_certified);
  expect_same_tree(ra, b.result());
  // The retraction ran and produced retracted vertices; its statistics are kept.
  EXPECT_GT(ra.stats.retraction_count, 0u);
  EXPECT_GT(ra.stats.contact_count, 0u);
  int retracted = 0;
  for (const auto& v : ra.tree) retracted += v.tag == VertexTag::Retracted ? 1 : 0;
  EXPECT_GT(retracted, 0);
  bool has_eps = false;
  for (const auto& s : ra.settings) has_eps = has_eps || (s.name == "contact_eps" && s.note.find("auto") != std::string::npos);
  EXPECT_TRUE(has_eps);
}

// Bidirectional RRRT solves the slot: two roots (start and goal), a path
// from start to goal whose every segment certifies again, and the same tree
// for the same seed. (Bidirectional basic RRT is tested in rrt_test.cpp: it
// needs far more iterations here.)
TEST(Bidirectional, TwoTreesJoinThroughTheSlotWithACertifiedPath) {
  const auto ctx = slot_context();
  const PlanningQuery query{at(-3, 2, 1), at(3, -2, -1)};
  const Termination budget = Termination::iterations(6000) || Termination::time_limit(120);
  for (const std::string name : {"birrrt"}) {
    SCOPED_TRACE(name);
    const auto a = make_planner(name, ctx, query, 3), b = make_planner(name, ctx, query, 3);
    ASSERT_EQ(a->solve(budget), PlannerStatus::ExactSolution) << a->result().message;
    ASSERT_EQ(b->solve(budget), PlannerStatus::ExactSolution);
    const PlannerResult& r = a->result();
    expect_same_tree(r, b->result());
    int roots = 0, goal_roots = 0;
    for (const auto& v : r.tree) {
      roots += v.parent < 0 ? 1 : 0;
      goal_roots += v.parent < 0 && v.tag == VertexTag::Goal ? 1 : 0;
      if (v.parent >= 0) {
        EXPECT_LT(static_cast<std::size_t>(v.parent), r.tree.size());
      }
    }
    EXPECT_EQ(roots, 2);
    EXPECT_EQ(goal_roots, 1);
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_EQ(r.path.front().translation, query.start.translation);
    EXPECT_EQ(r.path.back().translation, query.goal.translation);
    PlannerStatistics stats;
    MeteredBackend meter(*ctx->backend, stats);
    LocalPlannerSettings settings;
    settings.resolution = 0.1;
    settings.contact_tolerance = 1e-3;
    LocalPlanner lp(*ctx->space, meter, meter, settings, stats);
    for (std::size_t i = 1; i < r.path.size(); ++i)
      EXPECT_EQ(lp.certify(r.path[i - 1], r.path[i]).outcome, CertificationOutcome::Certified) << "segment " << i;
    bool crosses = false;
    for (const auto& q : r.path) crosses = crosses || std::abs(q.translation.x()) < 0.25;
    EXPECT_TRUE(crosses);
  }
}

// The portfolio (the default planner) on the slot: the race is decided by
// work, so the same seed gives the same winner, tree and path whatever the
// threads' timing; the winner's search is exactly that member's run alone
// with the seed, and no member solved with less work.
TEST(Portfolio, RaceByWorkIsReproducibleAndTheWinnerRepeatsAlone) {
  const auto ctx = slot_context();
  const PlanningQuery query{at(-3, 2, 1), at(3, -2, -1)};
  const Termination budget = Termination::iterations(100000) || Termination::time_limit(120);
  PortfolioPlanner a(ctx, query, 3), b(ctx, query, 3);
  ASSERT_EQ(a.solve(budget), PlannerStatus::ExactSolution) << a.result().message;
  ASSERT_EQ(b.solve(budget), PlannerStatus::ExactSolution) << b.result().message;
  EXPECT_EQ(a.winner(), b.winner());
  EXPECT_EQ(a.result().planner, "portfolio");
  EXPECT_TRUE(a.result().path_certified);
  expect_same_tree(a.result(), b.result());
  EXPECT_EQ(a.result().message.rfind(a.winner() + ": path found and certified (race by work: birrrt ", 0), 0u)
      << a.result().message;

  // Each member races with its own defaults (ranged-rrt's range and metric)
  // but for its race values (rrrt's 20 retraction iterations).
  const auto alone = make_planner(a.winner(), ctx, query, 3);
  for (const auto& [name, value] : PortfolioPlanner::race_values(a.winner())) alone->parameters().set(name, value);
  ASSERT_EQ(alone->solve(budget), PlannerStatus::ExactSolution);
  expect_same_tree(a.result(), alone->result());
  ASSERT_EQ(alone->result().path.size(), a.result().path.size());
  const std::uint64_t winner_work = search_work(alone->result().stats);
  const std::vector<std::uint64_t> work = a.member_work();  // birrrt, ranged-rrt, rrrt
  ASSERT_EQ(work.size(), 3u);
  const std::size_t w = a.winner() == "birrrt" ? 0 : a.winner() == "ranged-rrt" ? 1 : 2;
  EXPECT_EQ(work[w], winner_work);
  // The loser stopped once past the winner's lane work (or solved with more);
  // the second lane's work is both its stages'.
  const std::uint64_t second_lane = work[1] + work[2];
  if (w == 0) {
    EXPECT_GE(second_lane, winner_work) << a.result().message;
  } else {
    EXPECT_GE(work[0], w == 1 ? winner_work : second_lane) << a.result().message;
  }
  EXPECT_GT(winner_work, 0u);
}

// Members and their parameters: a member set is a choice; each member keeps
// its own defaults but for its race values (birrt's extend_stop is
// last_valid, rrrt's retraction_iterations 20) and gets what the user set
// on the portfolio where it has the parameter; bad values fail setup().
TEST(Portfolio, MembersAndParametersReachEachMember) {
  const auto ctx = slot_context();
  const PlanningQuery query{at(-3, 2, 1), at(3, -2, -1)};
  PortfolioPlanner defaults(ctx, query, 5);
  EXPECT_EQ(defaults.parameters().text("members"), "birrrt+ranged-rrt>rrrt");
  EXPECT_EQ(defaults.parameters().text("extend_stop"), "race");
  EXPECT_EQ(defaults.parameters().text("retraction_iterations"), "auto");
  defaults.setup();
  ASSERT_EQ(defaults.member(2).name(), "rrrt");
  EXPECT_EQ(defaults.member(2).parameters().text("retraction_iterations"), "20");
  EXPECT_EQ(defaults.member(0).parameters().text("retraction_iterations"), "5");  // birrrt: the paper's
  EXPECT_EQ(make_planner("rrrt", ctx, query, 5)->parameters().text("retraction_iterations"), "5");
  defaults.parameters().set("retraction_iterations", "5");  // set, even to the paper's: every member
  defaults.setup();
  EXPECT_EQ(defaults.member(2).parameters().text("retraction_iterations"), "5");
  defaults.parameters().set("retraction_iterations", "auto");
  defaults.parameters().set("members", "birrrt+birrt+ranged-rrt");
  defaults.parameters().set("goal_bias", "0.1");
  defaults.setup();
  ASSERT_EQ(defaults.member(1).name(), "birrt");
  EXPECT_EQ(defaults.member(1).parameters().text("extend_stop"), "last_valid");
  EXPECT_EQ(make_planner("birrt", ctx, query, 5)->parameters().text("extend_stop"), "contact");
  const ParameterSet& ranged = defaults.member(2).parameters();
  const ParameterSet own = make_planner("ranged-rrt", ctx, query, 5)->parameters();
  EXPECT_EQ(ranged.text("extend_stop"), "reached");
  EXPECT_EQ(ranged.text("range"), own.text("range"));
  EXPECT_EQ(ranged.text("rotation_weight"), "0.02");
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(defaults.member(i).parameters().text("goal_bias"), "0.1") << i;
  defaults.parameters().set("extend_stop", "contact");  // set: every member that has it
  defaults.setup();
  EXPECT_EQ(defaults.member(1).parameters().text("extend_stop"), "contact");
  EXPECT_EQ(defaults.member(2).parameters().text("extend_stop"), "contact");

  PortfolioPlanner p(ctx, query, 5);
  p.parameters().set("members", "birrrt+rrrt");
  p.parameters().set("goal_bias", "0.2");
  p.parameters().set("candidates", "8");
  ASSERT_EQ(p.solve(Termination::iterations(3000) || Termination::time_limit(120)), PlannerStatus::ExactSolution)
      << p.result().message;
  EXPECT_TRUE(p.winner() == "birrrt" || p.winner() == "rrrt") << p.winner();
  std::map<std::string, std::string> settings;
  for (const auto& s : p.result().settings) settings[s.name] = s.value;
  EXPECT_EQ(settings["goal_bias"], "0.2");
  EXPECT_EQ(settings["candidates"], "8");
  EXPECT_EQ(settings["members"], "birrrt+rrrt");
  EXPECT_EQ(PortfolioPlanner::lane_names("birrrt+rrrt+birrt"),
            (std::vector<std::vector<std::string>>{{"birrrt"}, {"rrrt"}, {"birrt"}}));
  EXPECT_EQ(PortfolioPlanner::lane_names("birrrt+ranged-rrt>rrrt"),
            (std::vector<std::vector<std::string>>{{"birrrt"}, {"ranged-rrt", "rrrt"}}));

  PortfolioPlanner bad(ctx, query, 5);
  EXPECT_THROW(bad.parameters().set("members", "rrt+nope"), rrrt::InputError);
  bad.parameters().set("range", "0");
  EXPECT_THROW(bad.setup(), rrrt::InputError);
}

// A lane of stages: ranged-rrt stops unsolved once its work passes
// stage_work, then rrrt searches from the start as it would alone with the
// seed; the lane's work is both stages' (the winner's solved work counts
// the first stage too), and the same seed gives the same result.
TEST(Portfolio, AStageThatUsesUpItsWorkHandsOverToTheNext) {
  const auto ctx = slot_context();
  const PlanningQuery query{at(-3, 2, 1), at(3, -2, -1)};
  const Termination budget = Termination::iterations(100000) || Termination::time_limit(120);
  auto staged = [&] {
    auto p = std::make_unique<PortfolioPlanner>(ctx, query, 4);
    p->parameters().set("members", "ranged-rrt>rrrt");
    p->parameters().set("stage_work", "2000");
    return p;
  };
  const auto a = staged(), b = staged();
  ASSERT_EQ(a->solve(budget), PlannerStatus::ExactSolution) << a->result().message;
  ASSERT_EQ(b->solve(budget), PlannerStatus::ExactSolution) << b->result().message;
  EXPECT_EQ(a->winner(), "rrrt") << a->result().message;
  expect_same_tree(a->result(), b->result());
  const std::vector<std::uint64_t> work = a->member_work();
  ASSERT_EQ(work.size(), 2u);
  EXPECT_GT(work[0], 2000u);  // stopped once past its budget, unsolved
  EXPECT_EQ(a->member(0).result().status, PlannerStatus::Timeout);
  EXPECT_TRUE(a->member(0).result().path.empty());

  const auto alone = make_planner("rrrt", ctx, query, 4);
  for (const auto& [name, value] : PortfolioPlanner::race_values("rrrt")) alone->parameters().set(name, value);
  ASSERT_EQ(alone->solve(budget), PlannerStatus::ExactSolution);
  expect_same_tree(a->result(), alone->result());
  EXPECT_EQ(work[1], search_work(alone->result().stats));
  EXPECT_NE(a->result().message.find("ranged-rrt " + std::to_string(work[0]) + " > rrrt " + std::to_string(work[1]) +
                                     " solved"),
            std::string::npos)
      << a->result().message;

  // A first stage that solves within its budget ends the lane.
  PortfolioPlanner roomy(ctx, query, 4);
  roomy.parameters().set("members", "rrrt>ranged-rrt");
  roomy.parameters().set("stage_work", std::to_string(work[1] + 1));
  ASSERT_EQ(roomy.solve(budget), PlannerStatus::ExactSolution) << roomy.result().message;
  EXPECT_EQ(roomy.winner(), "rrrt") << roomy.result().message;
  expect_same_tree(roomy.result(), alone->result());
  EXPECT_EQ(roomy.member_work()[1], 0u);
  EXPECT_EQ(roomy.result().message.find(" > "), std::string::npos) << roomy.result().message;
}

// A start in collision: the members' own answer, not a race.
TEST(Portfolio, InvalidStartIsTheMembersAnswer) {
  const auto ctx = slot_context();
  PortfolioPlanner p(ctx, PlanningQuery{at(0, 3, 0), at(3, -2, -1)}, 1);
  EXPECT_EQ(p.solve(Termination::iterations(10)), PlannerStatus::InvalidStart);
  EXPECT_NE(p.result().message.find("start"), std::string::npos) << p.result().message;
}

}  // namespace

// RRRT and bidirectional RRRT through the slot, with the exact backend.
#include "planning/planners/rrrt_planner.h"
#include "planning/planner_factory.h"

#include "../same_tree.h"
#include "../slot_scene.h"
#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include <map>

namespace {

using namespace rrrt::planning;
using namespace rrrt::test::slot;
using rrrt::test::expect_same_tree;

// RRRT solves the slot from a fixed seed with a certified path, and the
// same seed gives the same tree.
TEST(Rrrt, SolvesANarrowSlotWithCertifiedPathAndSameSeedSameTree) {
  const auto ctx = slot_context();
  const PlanningQuery query{at(-3, 2, 1), at(3, -2, -1)};
  const Termination budget = Termination::iterations(3000) || Termination::time_limit(120);
  Rrrt a(ctx, query, 5), b(ctx, query, 5);
  ASSERT_EQ(a.solve(budget), PlannerStatus::CertifiedSolution) << a.result().message;
  ASSERT_EQ(b.solve(budget), PlannerStatus::CertifiedSolution);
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
  for (const auto& s : ra.settings)
    has_eps = has_eps || (s.name == "contact_eps" && s.note.find("auto") != std::string::npos);
  EXPECT_TRUE(has_eps);
}

// Bidirectional RRRT solves the slot: two roots (start and goal), a path
// from start to goal whose every segment certifies again, and the same tree
// for the same seed. (Bidirectional basic RRT is tested in tree_planner_test.cpp: it
// needs far more iterations here.)
TEST(Bidirectional, TwoTreesJoinThroughTheSlotWithACertifiedPath) {
  const auto ctx = slot_context();
  const PlanningQuery query{at(-3, 2, 1), at(3, -2, -1)};
  const Termination budget = Termination::iterations(6000) || Termination::time_limit(120);
  for (const std::string name : {"birrrt"}) {
    SCOPED_TRACE(name);
    const auto a = make_planner(name, ctx, query, 3), b = make_planner(name, ctx, query, 3);
    ASSERT_EQ(a->solve(budget), PlannerStatus::CertifiedSolution) << a->result().message;
    ASSERT_EQ(b->solve(budget), PlannerStatus::CertifiedSolution);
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

// The late retraction: past late_retraction_work, retraction steps take
// late_retraction_iterations. From work 0 on it is the run with that many
// iterations from the start, tree for tree; never (inf, the default) it is
// the plain run; and the two differ, so the switch is what changed them.
TEST(Bidirectional, LateRetractionSwitchesTheIterationCapAtItsWork) {
  const auto ctx = slot_context();
  const PlanningQuery query{at(-3, 2, 1), at(3, -2, -1)};
  const Termination budget = Termination::iterations(6000) || Termination::time_limit(120);
  auto run = [&](std::map<std::string, std::string> values) {
    auto p = make_planner("birrrt", ctx, query, 3);
    p->parameters().set("certify_background", "false");
    for (const auto& [name, value] : values) p->parameters().set(name, value);
    EXPECT_EQ(p->solve(budget), PlannerStatus::CertifiedSolution) << p->result().message;
    return p->result();
  };
  const PlannerResult paper = run({});
  const PlannerResult twenty = run({{"retraction_iterations", "20"}});
  expect_same_tree(run({{"late_retraction_work", "0"}}), twenty);
  expect_same_tree(run({{"late_retraction_work", "inf"}, {"late_retraction_iterations", "40"}}), paper);
  EXPECT_NE(paper.tree.size(), twenty.tree.size());
}

}  // namespace

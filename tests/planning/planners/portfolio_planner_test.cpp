// The portfolio (the default planner) through the slot.
#include "planning/planners/portfolio_planner.h"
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

// The portfolio (the default planner) on the slot: the race is decided by
// work, so the same seed gives the same winner, tree and path whatever the
// threads' timing; the winner's search is exactly that member's run alone
// with the seed, and no member solved with less work.
TEST(Portfolio, RaceByWorkIsReproducibleAndTheWinnerRepeatsAlone) {
  const auto ctx = slot_context();
  const PlanningQuery query{at(-3, 2, 1), at(3, -2, -1)};
  const Termination budget = Termination::iterations(100000) || Termination::time_limit(120);
  PortfolioPlanner a(ctx, query, 3), b(ctx, query, 3);
  ASSERT_EQ(a.solve(budget), PlannerStatus::CertifiedSolution) << a.result().message;
  ASSERT_EQ(b.solve(budget), PlannerStatus::CertifiedSolution) << b.result().message;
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
  ASSERT_EQ(alone->solve(budget), PlannerStatus::CertifiedSolution);
  expect_same_tree(a.result(), alone->result());
  ASSERT_EQ(alone->result().path.size(), a.result().path.size());
  const std::uint64_t winner_work = search_work(alone->result().stats);
  const std::vector<std::uint64_t> work = a.member_work();  // birrrt, ranged-rrt, rrrt, birrrt again
  ASSERT_EQ(work.size(), 4u);
  const std::size_t w = a.winner_index();
  ASSERT_LT(w, 3u) << a.result().message;  // the second birrrt starts only after rrrt's budget
  EXPECT_EQ(a.member(w).name(), a.winner());
  EXPECT_EQ(work[w], winner_work);
  EXPECT_EQ(work[3], 0u);
  // The loser stopped once past the winner's lane work (or solved with more);
  // the second lane's work is its stages'.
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
  EXPECT_EQ(defaults.parameters().text("members"), "birrrt+ranged-rrt>rrrt>birrrt");
  EXPECT_EQ(defaults.parameters().text("extend_stop"), "race");
  EXPECT_EQ(defaults.parameters().text("retraction_iterations"), "auto");
  defaults.setup();
  ASSERT_EQ(defaults.member(2).name(), "rrrt");
  EXPECT_EQ(defaults.member(2).parameters().text("retraction_iterations"), "20");
  EXPECT_EQ(defaults.member(0).parameters().text("retraction_iterations"), "5");  // birrrt: the paper's
  // ... until its work passes ranged-rrt's stage; rrrt slides as far from the start.
  EXPECT_EQ(defaults.parameters().text("late_retraction_work"), "auto");
  EXPECT_EQ(defaults.member(0).parameters().real("late_retraction_work"), 8e6);
  EXPECT_EQ(defaults.member(2).parameters().text("late_retraction_work"), "inf");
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
  ASSERT_EQ(p.solve(Termination::iterations(3000) || Termination::time_limit(120)), PlannerStatus::CertifiedSolution)
      << p.result().message;
  EXPECT_TRUE(p.winner() == "birrrt" || p.winner() == "rrrt") << p.winner();
  std::map<std::string, std::string> settings;
  for (const auto& s : p.result().settings) settings[s.name] = s.value;
  EXPECT_EQ(settings["goal_bias"], "0.2");
  EXPECT_EQ(settings["candidates"], "8");
  EXPECT_EQ(settings["members"], "birrrt+rrrt");
  EXPECT_EQ(PortfolioPlanner::lane_names("birrrt+rrrt+birrt"),
            (std::vector<std::vector<std::string>>{{"birrrt"}, {"rrrt"}, {"birrt"}}));
  EXPECT_EQ(PortfolioPlanner::lane_names("birrrt+ranged-rrt>rrrt>birrrt"),
            (std::vector<std::vector<std::string>>{{"birrrt"}, {"ranged-rrt", "rrrt", "birrrt"}}));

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
  ASSERT_EQ(a->solve(budget), PlannerStatus::CertifiedSolution) << a->result().message;
  ASSERT_EQ(b->solve(budget), PlannerStatus::CertifiedSolution) << b->result().message;
  EXPECT_EQ(a->winner(), "rrrt") << a->result().message;
  expect_same_tree(a->result(), b->result());
  const std::vector<std::uint64_t> work = a->member_work();
  ASSERT_EQ(work.size(), 2u);
  EXPECT_GT(work[0], 2000u);  // stopped once past its budget, unsolved
  EXPECT_EQ(a->member(0).result().status, PlannerStatus::Timeout);
  EXPECT_TRUE(a->member(0).result().path.empty());

  const auto alone = make_planner("rrrt", ctx, query, 4);
  for (const auto& [name, value] : PortfolioPlanner::race_values("rrrt")) alone->parameters().set(name, value);
  ASSERT_EQ(alone->solve(budget), PlannerStatus::CertifiedSolution);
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
  ASSERT_EQ(roomy.solve(budget), PlannerStatus::CertifiedSolution) << roomy.result().message;
  EXPECT_EQ(roomy.winner(), "rrrt") << roomy.result().message;
  expect_same_tree(roomy.result(), alone->result());
  EXPECT_EQ(roomy.member_work()[1], 0u);
  EXPECT_EQ(roomy.result().message.find(" > "), std::string::npos) << roomy.result().message;
}

// Growing budgets and repeated members: in ranged-rrt>rrrt>birrrt the
// first stage stops past stage_work, the second past stage_growth times
// that, and the last runs unbudgeted; the repeated birrrt runs with its own
// seed, exactly as birrrt alone with that seed (its race values added), and
// the message names that seed.
TEST(Portfolio, LaterStagesGetGrowingBudgetsAndARepeatedMemberItsOwnSeed) {
  const auto ctx = slot_context();
  const PlanningQuery query{at(-3, 2, 1), at(3, -2, -1)};
  const Termination budget = Termination::iterations(100000) || Termination::time_limit(120);
  PortfolioPlanner p(ctx, query, 4);
  p.parameters().set("members", "ranged-rrt>rrrt>birrrt");
  p.parameters().set("stage_work", "5000");
  p.parameters().set("stage_growth", "3");
  ASSERT_EQ(p.solve(budget), PlannerStatus::CertifiedSolution) << p.result().message;
  const std::vector<std::uint64_t> work = p.member_work();
  ASSERT_EQ(work.size(), 3u);
  EXPECT_GT(work[0], 5000u);
  // rrrt: three times the first budget, used up (one iteration past it, not three times more).
  EXPECT_GT(work[1], 15000u) << p.result().message;
  EXPECT_LT(work[1], 45000u) << p.result().message;
  EXPECT_EQ(p.winner_index(), 2u) << p.result().message;
  EXPECT_EQ(p.result().seed, 4u);
  EXPECT_EQ(p.member_seed(0), 4u);
  EXPECT_EQ(p.member_seed(2), 4u);  // the first birrrt of this set
  EXPECT_EQ(PortfolioPlanner::repeat_seed(4, 0), 4u);
  EXPECT_NE(PortfolioPlanner::repeat_seed(4, 1), 4u);
  EXPECT_NE(PortfolioPlanner::repeat_seed(4, 1), PortfolioPlanner::repeat_seed(5, 1));

  PortfolioPlanner twice(ctx, query, 4);
  twice.parameters().set("members", "birrrt+birrrt");
  ASSERT_EQ(twice.solve(budget), PlannerStatus::CertifiedSolution) << twice.result().message;
  const std::uint64_t second = PortfolioPlanner::repeat_seed(4, 1);
  EXPECT_EQ(twice.member_seed(1), second);
  EXPECT_NE(twice.result().message.find("birrrt (seed " + std::to_string(second) + ") "), std::string::npos)
      << twice.result().message;
  const std::size_t w = twice.winner_index();
  const auto alone = make_planner("birrrt", ctx, query, twice.member_seed(w));
  for (const auto& [name, value] : PortfolioPlanner::race_values("birrrt")) alone->parameters().set(name, value);
  alone->parameters().set("certify_background", "false");
  ASSERT_EQ(alone->solve(budget), PlannerStatus::CertifiedSolution);
  expect_same_tree(twice.result(), alone->result());
  const auto other = make_planner("birrrt", ctx, query, twice.member_seed(1 - w));
  for (const auto& [name, value] : PortfolioPlanner::race_values("birrrt")) other->parameters().set(name, value);
  other->parameters().set("certify_background", "false");
  ASSERT_EQ(other->solve(budget), PlannerStatus::CertifiedSolution);
  EXPECT_NE(other->result().tree.size(), alone->result().tree.size());  // two searches, not one twice
}

// A start in collision: the members' own answer, not a race.
TEST(Portfolio, InvalidStartIsTheMembersAnswer) {
  const auto ctx = slot_context();
  PortfolioPlanner p(ctx, PlanningQuery{at(0, 3, 0), at(3, -2, -1)}, 1);
  EXPECT_EQ(p.solve(Termination::iterations(10)), PlannerStatus::InvalidStart);
  EXPECT_NE(p.result().message.find("start"), std::string::npos) << p.result().message;
}

}  // namespace

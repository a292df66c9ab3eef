#include "planning/ompl/rrrt_as_ompl_planner.h"

#include "geometry/input_error.h"
#include "planning/ompl/ompl_bridge.h"
#include "support/test_meshes.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using rrrt::geometry::Pose;
using rrrt::test::box_mesh;
using V = Eigen::Vector3d;

// A cube robot (side 0.6) and a wall at x in [-0.25, 0.25] across the box
// [-4, 4]^3 with one square hole (y in [1.5, 3.5], z in [-1, 1]); start and
// goal on either side at y = -2, so the straight line is blocked.
rrrt::geometry::Scene wall_scene() {
  rrrt::geometry::Scene s;
  s.robot = box_mesh(V(-0.3, -0.3, -0.3), V(0.3, 0.3, 0.3));
  s.obstacles = {box_mesh(V(-0.25, -4, -4), V(0.25, 1.5, 4)), box_mesh(V(-0.25, 3.5, -4), V(0.25, 4, 4)),
                 box_mesh(V(-0.25, 1.5, 1), V(0.25, 3.5, 4)), box_mesh(V(-0.25, 1.5, -4), V(0.25, 3.5, -1))};
  return s;
}

Pose at(double x, double y, double z = 0) { return Pose(V(x, y, z), Eigen::Quaterniond::Identity()); }

struct WallProblem {
  std::shared_ptr<ob::SE3StateSpace> space = std::make_shared<ob::SE3StateSpace>();
  std::unique_ptr<og::SimpleSetup> ss;
  std::shared_ptr<rrrt::ompl_bridge::RrrtAsOmplPlanner> planner;

  explicit WallProblem(const Pose& start = at(-3, -2), const Pose& goal = at(3, -2)) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ob::RealVectorBounds b(3);
    b.setLow(-4);
    b.setHigh(4);
    space->setBounds(b);
    ss = std::make_unique<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State*) { return true; });  // RRRT uses its own backend
    ob::ScopedState<> s(space), g(space);
    rrrt::ompl_bridge::to_state(start, s.get());
    rrrt::ompl_bridge::to_state(goal, g.get());
    ss->setStartAndGoalStates(s, g);
    planner =
        std::make_shared<rrrt::ompl_bridge::RrrtAsOmplPlanner>(ss->getSpaceInformation(), wall_scene(), "cgal", "rrrt");
    ss->setPlanner(planner);
    ss->setup();
  }
};

TEST(RrrtAsOmplPlanner, SolvesThroughTheHoleWithACertifiedPathAndFillsPlannerData) {
  WallProblem s;
  EXPECT_EQ(s.planner->getName(), "RRRT");
  s.planner->params().setParam("seed", "3");
  ASSERT_EQ(s.ss->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_TRUE(s.ss->haveExactSolutionPath());
  const og::PathGeometric& path = s.ss->getSolutionPath();
  const auto& r = s.planner->rrrtResult();
  EXPECT_TRUE(r.path_certified);
  EXPECT_EQ(r.seed, 3u);
  ASSERT_EQ(path.getStateCount(), r.path.size());
  const Pose first = rrrt::ompl_bridge::to_pose(path.getState(0));
  const Pose last = rrrt::ompl_bridge::to_pose(path.getState(static_cast<unsigned>(path.getStateCount() - 1)));
  EXPECT_EQ(first.translation, V(-3, -2, 0));
  EXPECT_EQ(last.translation, V(3, -2, 0));
  // The path crosses the wall's plane, so it went through the hole.
  bool crossed_in_hole = false;
  for (std::size_t i = 1; i < r.path.size(); ++i)
    if ((r.path[i - 1].translation.x() < 0) != (r.path[i].translation.x() < 0))
      crossed_in_hole = crossed_in_hole || r.path[i].translation.y() > 1.0 || r.path[i - 1].translation.y() > 1.0;
  EXPECT_TRUE(crossed_in_hole);

  ob::PlannerData data(s.ss->getSpaceInformation());
  s.planner->getPlannerData(data);
  std::size_t live = 0;
  for (const auto& v : r.tree) live += v.pruned ? 0 : 1;
  EXPECT_GT(data.numVertices(), 2u);
  EXPECT_LE(data.numVertices(), live);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
  EXPECT_EQ(data.numEdges(), data.numVertices() - 1);  // a tree
  EXPECT_EQ(data.properties.at("rrrt seed INTEGER"), "3");
  EXPECT_EQ(data.properties.at("rrrt certified BOOLEAN"), "1");
}

TEST(RrrtAsOmplPlanner, FixedSeedRepeatsAfterClearAndSeedZeroDrawsNewSeeds) {
  WallProblem s;
  s.planner->params().setParam("seed", "5");
  const auto budget = [] { return ob::timedPlannerTerminationCondition(60.0); };
  ASSERT_EQ(s.planner->solve(budget()), ob::PlannerStatus::EXACT_SOLUTION);
  const auto first = s.planner->rrrtResult();
  s.planner->clear();
  s.ss->getProblemDefinition()->clearSolutionPaths();
  ASSERT_EQ(s.planner->solve(budget()), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& second = s.planner->rrrtResult();
  ASSERT_EQ(first.path.size(), second.path.size());
  for (std::size_t i = 0; i < first.path.size(); ++i) EXPECT_EQ(first.path[i].translation, second.path[i].translation);
  EXPECT_EQ(first.tree.size(), second.tree.size());

  s.planner->params().setParam("seed", "0");
  s.planner->clear();
  s.planner->solve(budget());
  const std::uint64_t a = s.planner->rrrtResult().seed;
  s.planner->clear();
  s.planner->solve(budget());
  EXPECT_NE(a, s.planner->rrrtResult().seed);
}

TEST(RrrtAsOmplPlanner, DeclaresRrrtParametersForOmpl) {
  WallProblem s;
  auto& params = s.planner->params();
  for (const char* name : {"goal_bias", "range", "retraction_iterations", "resolution", "seed"})
    EXPECT_TRUE(params.hasParam(name)) << name;
  EXPECT_TRUE(params.setParam("goal_bias", "0.2"));
  EXPECT_EQ(s.planner->rrrtParameters().real("goal_bias"), 0.2);
  EXPECT_EQ(params.getParam("goal_bias")->getValue(), "0.2");
  EXPECT_THROW(params.setParam("goal_bias", "1.5"), rrrt::InputError);
  EXPECT_THROW(params.setParam("seed", "-1"), rrrt::InputError);
  std::map<std::string, std::string> all;
  params.getParams(all);  // what OMPL's Benchmark records
  EXPECT_EQ(all.at("goal_bias"), "0.2");
  EXPECT_EQ(all.at("resolution"), "auto");
}

TEST(RrrtAsOmplPlanner, StartInCollisionIsInvalidStartAndAnImmediateStopIsATimeoutWithoutPath) {
  {
    WallProblem s(at(0, 0), at(3, -2));  // inside the wall
    EXPECT_EQ(s.planner->solve(ob::timedPlannerTerminationCondition(10.0)), ob::PlannerStatus::INVALID_START);
  }
  WallProblem s;
  EXPECT_EQ(s.planner->solve(ob::PlannerTerminationCondition([] { return true; })), ob::PlannerStatus::TIMEOUT);
  EXPECT_FALSE(s.ss->getProblemDefinition()->hasSolution());
}

TEST(RrrtAsOmplPlanner, BidirectionalRrrtGivesTwoTreesInPlannerData) {
  WallProblem s;
  auto bi = std::make_shared<rrrt::ompl_bridge::RrrtAsOmplPlanner>(s.ss->getSpaceInformation(), wall_scene(), "cgal",
                                                                   "birrrt");
  EXPECT_EQ(bi->getName(), "BiRRRT");
  bi->setProblemDefinition(s.ss->getProblemDefinition());
  bi->params().setParam("seed", "2");
  ASSERT_EQ(bi->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(bi->rrrtResult().path_certified);
  ob::PlannerData data(s.ss->getSpaceInformation());
  bi->getPlannerData(data);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
  EXPECT_EQ(data.numEdges(), data.numVertices() - 2);  // two trees
}

// The default planner solves under OMPL with a certified path and says which
// member won.
TEST(RrrtAsOmplPlanner, DefaultPortfolioSolvesWithACertifiedPath) {
  WallProblem s;
  auto portfolio = std::make_shared<rrrt::ompl_bridge::RrrtAsOmplPlanner>(s.ss->getSpaceInformation(), wall_scene());
  portfolio->setProblemDefinition(s.ss->getProblemDefinition());
  portfolio->params().setParam("seed", "4");
  ASSERT_EQ(portfolio->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(portfolio->rrrtResult().path_certified);
  EXPECT_EQ(portfolio->rrrtResult().planner, "portfolio");
  EXPECT_NE(portfolio->rrrtResult().message.find("(race by work: birrrt "), std::string::npos)
      << portfolio->rrrtResult().message;
}

TEST(RrrtAsOmplPlanner, RunsOtherRrrtPlannersByNameAndRejectsUnknownOnes) {
  WallProblem s;
  auto rrt =
      std::make_shared<rrrt::ompl_bridge::RrrtAsOmplPlanner>(s.ss->getSpaceInformation(), wall_scene(), "cgal", "rrt");
  EXPECT_EQ(rrt->getName(), "rrrt_rrt");
  // The default is the portfolio, under a name of its own.
  EXPECT_EQ(rrrt::ompl_bridge::RrrtAsOmplPlanner(s.ss->getSpaceInformation(), wall_scene()).getName(), "RRRTPortfolio");
  EXPECT_FALSE(rrt->params().hasParam("retraction_iterations"));  // basic RRT has no retraction
  EXPECT_TRUE(rrt->params().hasParam("goal_bias"));
  EXPECT_THROW(rrrt::ompl_bridge::RrrtAsOmplPlanner(s.ss->getSpaceInformation(), wall_scene(), "cgal", "nope"),
               rrrt::InputError);
  EXPECT_THROW(rrrt::ompl_bridge::RrrtAsOmplPlanner(s.ss->getSpaceInformation(), wall_scene(), "nope"),
               rrrt::InputError);
}

TEST(RrrtAsOmplPlanner, RejectsASpaceThatIsNotSe3) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  space->setBounds(-1, 1);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  EXPECT_THROW(rrrt::ompl_bridge::RrrtAsOmplPlanner(si, wall_scene()), rrrt::InputError);
}

}  // namespace

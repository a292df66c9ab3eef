// `rrrt plan` end to end on a tiny generated problem (OBJ meshes written here).
#include "geometry/collision_backend.h"

#include <gtest/gtest.h>

#include "support/cli_run.h"
#include "support/scratch_dir.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using rrrt::test::read_file;

using rrrt::test::CliRun;
using rrrt::test::run_rrrt;

// Appends an axis-aligned box (12 triangles, closed) to an OBJ text.
void add_box(std::ostringstream& obj, int& base, double x0, double y0, double z0, double x1, double y1, double z1) {
  for (int i = 0; i < 8; ++i)
    obj << "v " << (i & 1 ? x1 : x0) << ' ' << (i & 2 ? y1 : y0) << ' ' << (i & 4 ? z1 : z0) << "\n";
  const int f[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                        {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (const auto& t : f) obj << "f " << base + t[0] + 1 << ' ' << base + t[1] + 1 << ' ' << base + t[2] + 1 << "\n";
  base += 8;
}

class PlanCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rrrt_plan_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ostringstream robot, world;
    int rb = 0, wb = 0;
    add_box(robot, rb, -0.4, -0.4, -0.4, 0.4, 0.4, 0.4);
    // A wall at x in [-0.25, 0.25] with a square hole y in [1.5, 3.5], z in [-1, 1].
    add_box(world, wb, -0.25, -4, -4, 0.25, 1.5, 4);
    add_box(world, wb, -0.25, 3.5, -4, 0.25, 4, 4);
    add_box(world, wb, -0.25, 1.5, 1, 0.25, 3.5, 4);
    add_box(world, wb, -0.25, 1.5, -4, 0.25, 3.5, -1);
    std::ofstream(dir_ / "robot.obj") << robot.str();
    std::ofstream(dir_ / "world.obj") << world.str();
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string cfg(const std::string& start = "-3 -2 0", const std::string& goal = "3 -2 0",
                  const std::string& min = "-4 -4 -4", const std::string& extra = "") {
    auto xyz = [](const std::string& prefix, const std::string& v) {
      std::istringstream in(v);
      std::string x, y, z;
      in >> x >> y >> z;
      return prefix + ".x = " + x + "\n" + prefix + ".y = " + y + "\n" + prefix + ".z = " + z + "\n";
    };
    // One file per call: a test may build several before running them.
    const fs::path p = dir_ / ("tiny" + std::to_string(files_++) + ".cfg");
    std::ofstream(p) << "[problem]\nname = tiny\nrobot = robot.obj\nworld = world.obj\n"
                     << xyz("start", start) << "start.theta = 0\nstart.axis.x = 1\nstart.axis.y = 0\nstart.axis.z = 0\n"
                     << xyz("goal", goal) << "goal.theta = 0\ngoal.axis.x = 1\ngoal.axis.y = 0\ngoal.axis.z = 0\n"
                     << xyz("volume.min", min) << xyz("volume.max", "4 4 4") << "\n[benchmark]\ntime_limit = 30\n"
                     << "\n[rrrt]\nrobot_origin = mesh\n"
                     << extra;
    return p.string();
  }
  fs::path dir_;
  int files_ = 0;
};

// Whether the exact backend can certify (its distance query).
bool exact_backend_has_distance() {
  rrrt::geometry::Scene scene;
  scene.robot.vertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
  scene.robot.triangles = {{0, 1, 2}};
  return rrrt::geometry::make_collision_backend("cgal", scene)->capabilities().distance;
}

TEST_F(PlanCommand, SolvesWritesOutputsAndIsDeterministic) {
  const std::string c = cfg();
  if (!exact_backend_has_distance()) {
    // Nothing can be certified: the planner stops at its first path, unsolved.
    const CliRun r = run_rrrt("plan " + c + " --seed 5");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("NOT certified"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("has no distance query"), std::string::npos) << r.output;
    return;
  }
  std::vector<std::string> paths, trees;
  for (int k = 0; k < 2; ++k) {
    const fs::path path = dir_ / ("p" + std::to_string(k) + ".path");
    const fs::path tree = dir_ / ("t" + std::to_string(k) + ".tree");
    const fs::path stats = dir_ / ("s" + std::to_string(k) + ".json");
    const CliRun r = run_rrrt("plan " + c + " --planner rrt --seed 5 --path-out " + path.string() + " --tree-out " +
                              tree.string() + " --stats-json " + stats.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("rrt on tiny (seed 5): solved in"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("certified"), std::string::npos) << r.output;
    const std::string json = read_file(stats);
    EXPECT_NE(json.find("\"solved\": true"), std::string::npos) << json;
    EXPECT_NE(json.find("\"certified\": true"), std::string::npos);
    EXPECT_NE(json.find("\"resolution\": \"0.08\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"collision_queries\""), std::string::npos);
    paths.push_back(read_file(path));
    // Drop the time column (4th) of the tree file; the rest must match.
    std::istringstream in(read_file(tree));
    std::string line, stripped;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string f;
      int i = 0;
      while (std::getline(fields, f, ',')) {
        if (i++ != 3) stripped += f + ",";
      }
      stripped += "\n";
    }
    trees.push_back(stripped);
  }
  EXPECT_EQ(paths[0], paths[1]);
  EXPECT_EQ(trees[0], trees[1]);
  EXPECT_EQ(paths[0].substr(0, paths[0].find('\n')), "-3 -2 0 0 0 0 1");
  EXPECT_GT(std::count(trees[0].begin(), trees[0].end(), '\n'), 3);
}

TEST_F(PlanCommand, NotSolvedInTimeExitsOne) {
  const CliRun r = run_rrrt("plan " + cfg() + " --time-limit 1e-9 --quiet");
  EXPECT_EQ(r.status, 1) << r.output;
  // --quiet drops only the progress line (never shown off a terminal anyway).
  EXPECT_NE(r.output.find("not solved (timeout)"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 2) << r.output;
  const CliRun s = run_rrrt("plan " + cfg() + " --time-limit 1e-9");
  EXPECT_EQ(s.status, 1);
  EXPECT_NE(s.output.find("not solved (timeout)"), std::string::npos) << s.output;
}

TEST_F(PlanCommand, BadInputsExitTwoWithAClearMessage) {
  struct Case {
    std::string args;
    std::string needle;
  };
  const std::vector<Case> cases = {
      {"plan " + cfg("0 0 0"), "start is in collision (robot triangle"},
      {"plan " + cfg("-3 -2 0", "0 2.5 3.5"), "goal is in collision"},
      {"plan " + cfg("-3 -2 0", "5 -2 0"), "goal position (5, -2, 0) is outside the position bounds"},
      {"plan " + cfg("-3 -2 0", "3 -2 0", "4 -4 -4"), "degenerate position bounds: volume.min.x"},
      {"plan " + cfg() + " --time-limit 0", "--time-limit: 0 is not a positive number"},
      {"plan " + cfg() + " --time-limit -3", "--time-limit"},
      {"plan " + cfg() + " --planner prm", "unknown planner 'prm' (known: portfolio, rrt"},
      {"plan " + cfg() + " --goal-bias 2", "parameter goal_bias: 2 is out of range"},
      {"plan " + cfg() + " --param nonsense=1", "unknown parameter 'nonsense'"},
      {"plan " + cfg() + " --param range", "not NAME=VALUE"},
      {"plan " + cfg() + " --backend octree", "octree"},
      // FCL answers no contact queries: every planner that retracts refuses it
      // at setup, the portfolio's racing threads included.
      {"plan " + cfg() + " --backend fcl", "the retraction needs contact queries, which backend 'fcl' does not answer"},
      {"plan " + cfg() + " --backend fcl --planner rrrt", "the retraction needs contact queries"},
      {"plan " + cfg() + " --backend fcl --planner birrrt", "the retraction needs contact queries"},
      {"plan " + (dir_ / "missing.cfg").string(), "missing.cfg"},
      {"plan " + cfg() + " --tree-out " + (dir_ / "no" / "such" / "dir.tree").string(), "dir.tree"},
  };
  for (const auto& c : cases) {
    const CliRun r = run_rrrt(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.needle), std::string::npos) << c.args << "\n" << r.output;
  }
}

TEST_F(PlanCommand, ListsParameters) {
  const CliRun r = run_rrrt("plan " + cfg() + " --list-params");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("goal_bias = 0.05 (probability) in [0, 1]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("resolution = auto"), std::string::npos);
}

}  // namespace

namespace {

TEST_F(PlanCommand, RunsOmplPlannersWithExactCertification) {
  const fs::path path = dir_ / "ompl.path";
  const CliRun r =
      run_rrrt("plan " + cfg() + " --planner ompl:RRTConnect --seed 3 --time-limit 30 --path-out " + path.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("ompl:RRTConnect on tiny (seed 3): solved in"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("certified"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(path).substr(0, read_file(path).find('\n')), "-3 -2 0 0 0 0 1");
  const CliRun bad = run_rrrt("plan " + cfg() + " --planner ompl:Nope");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("unknown OMPL planner 'ompl:Nope' (expected one of: BKPIECE1"), std::string::npos)
      << bad.output;
}

TEST_F(PlanCommand, RendersTheRunToAPng) {
  const fs::path png = dir_ / "run.png";
  const CliRun r = run_rrrt("plan " + cfg() + " --planner rrt --seed 5 --render " + png.string() + " --size 64x48");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 100u);
  const CliRun bad = run_rrrt("plan " + cfg() + " --render " + (dir_ / "run.txt").string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_FALSE(fs::exists(dir_ / "run.txt"));
}

}  // namespace

// The OMPL.app baseline: OMPL's planner with FCL and OMPL's discrete check,
// the cfg's [planner] options applied as OMPL.app applies them, solved as
// OMPL says, the path certified after the clock.
TEST_F(PlanCommand, RunsTheOmplAppBaselineWithTheCfgsPlannerOptions) {
  const fs::path path = dir_ / "baseline.path", stats = dir_ / "baseline.json";
  const std::string problem = cfg("-3 -2 0", "3 -2 0", "-4 -4 -4", "\n[planner]\nrrtconnect=\nrrtconnect.range=0.5\n");
  const CliRun r = run_rrrt("plan " + problem + " --planner omplapp:RRTConnect --seed 3 --path-out " + path.string() +
                            " --stats-json " + stats.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("omplapp:RRTConnect on tiny (seed 3): solved in"), std::string::npos) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("certified after the clock: (certified|collides at segment)")))
      << r.output;
  const std::string json = read_file(stats);
  EXPECT_NE(json.find("\"baseline\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"backend\": \"fcl\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"range\": \"0.5\""), std::string::npos) << json;
  // range 0.5 reached OMPL's RRTConnect: no step of the raw path is longer
  // (SE(3) distance = translation + rotation angle, so translation <= 0.5).
  std::istringstream in(read_file(path));
  std::vector<Eigen::Vector3d> points;
  for (double x, y, z, qx, qy, qz, qw; in >> x >> y >> z >> qx >> qy >> qz >> qw;) points.emplace_back(x, y, z);
  ASSERT_GE(points.size(), 13u);  // at least 6 / 0.5 steps from x = -3 to 3
  for (std::size_t i = 1; i < points.size(); ++i) EXPECT_LE((points[i] - points[i - 1]).norm(), 0.5 + 1e-9) << i;
}

TEST_F(PlanCommand, OmplAppBaselineRefusesWhatOmplAppCannotApply) {
  CliRun r = run_rrrt("plan " + cfg("-3 -2 0", "3 -2 0", "-4 -4 -4", "\n[planner]\nrrt.range=wide\n") +
                      " --planner omplapp:RRT");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("option 'rrt.range=wide'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[planner] entry 1"), std::string::npos) << r.output;
  r = run_rrrt("plan " + cfg("-3 -2 0", "3 -2 0", "-4 -4 -4", "\n[planner]\nrrt.nope=1\n") + " --planner omplapp:RRT");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("its parameters: "), std::string::npos) << r.output;
  r = run_rrrt("plan " + cfg("-3 -2 0", "3 -2 0", "-4 -4 -4", "\n[problem]\nsampler = nope\n") +
               " --planner omplapp:RRT");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("tiny[0-9]+\\.cfg: sampler = nope .*unknown value 'nope'")))
      << r.output;
  r = run_rrrt("plan " + cfg() + " --planner omplapp:Nope");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("unknown planner 'omplapp:Nope'"), std::string::npos) << r.output;
  for (const char* threads : {"@0", "@x", "@65", "@2x"}) {
    r = run_rrrt("plan " + cfg() + " --planner omplapp:RRT" + threads);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(std::string("'") + threads + "' is not a thread count (expected @1 to @64)"),
              std::string::npos)
        << r.output;
  }
}

// NAME@2: two instances of OMPL's planner under ParallelPlan, recorded under
// that name, the path certified after the clock as for one thread.
TEST_F(PlanCommand, OmplAppBaselineOnTwoThreadsRunsParallelPlan) {
  const fs::path stats = dir_ / "parallel.json";
  const CliRun r =
      run_rrrt("plan " + cfg() + " --planner omplapp:RRTConnect@2 --seed 2 --stats-json " + stats.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("omplapp:RRTConnect@2 on tiny (seed 2): solved in"), std::string::npos) << r.output;
  const std::string json = read_file(stats);
  EXPECT_NE(json.find("\"planner\": \"omplapp:RRTConnect@2\""), std::string::npos) << json;
  EXPECT_TRUE(std::regex_search(json, std::regex("\"path_check\": \"(certified|collides at segment)"))) << json;
}

// With no --planner, rrrt plan races birrrt and ranged-rrt, then rrrt (the
// portfolio), and names the winner.
TEST_F(PlanCommand, DefaultPlannerIsThePortfolio) {
  const fs::path stats = dir_ / "default.json";
  const CliRun r = run_rrrt("plan " + cfg() + " --seed 4 --stats-json " + stats.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("portfolio on tiny (seed 4): solved in"), std::string::npos) << r.output;
  const std::string json = read_file(stats);
  EXPECT_TRUE(std::regex_search(json, std::regex("\"message\": \"(birrrt|ranged-rrt|rrrt): path found and certified "
                                                 "\\(race by work: birrrt [0-9]+( solved)?, ranged-rrt [0-9]+"
                                                 "( solved)?( > rrrt [0-9]+( solved)?)?\\)\"")))
      << json;
  EXPECT_NE(json.find("\"members\": \"birrrt+ranged-rrt>rrrt>birrrt\""), std::string::npos) << json;
}

// Runs the rrrt program (RRRT_EXE): `rrrt check` and `rrrt mesh-info`.
#include "support/shared_data.h"

#include <gtest/gtest.h>

#include "support/cli_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;

namespace {

using rrrt::test::CliRun;
CliRun run(const std::string& args) { return rrrt::test::run_rrrt(args); }

bool matches(const std::string& text, const std::string& pattern) {
  return std::regex_search(text, std::regex(pattern));
}

// Runs `rrrt ARGS`; expects exit `status` and output matching `pattern`.
CliRun expect_run(const std::string& args, int status, const std::string& pattern) {
  const CliRun r = run(args);
  EXPECT_EQ(r.status, status) << args << "\n" << r.output;
  EXPECT_TRUE(matches(r.output, pattern)) << args << "\n" << r.output;
  return r;
}

// A tiny problem: a unit right triangle as robot (origin: its vertex mean),
// a wall triangle x = 5 as world.
class CheckCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rrrt_check_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ofstream(dir_ / "robot.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir_ / "world.off") << "OFF\n3 1 0\n5 -10 -10\n5 10 -10\n5 0 10\n3 0 1 2\n";
    cfg_ = write(
        "p.cfg",
        "[problem]\nname = tiny\nrobot = robot.obj\nworld = world.off\n"
        "start.x = 0\nstart.y = 0\nstart.z = 0\nstart.theta = 0\nstart.axis.x = 1\nstart.axis.y = 0\nstart.axis.z = 0\n"
        "goal.x = 5\ngoal.y = 0\ngoal.z = 0\ngoal.theta = 0\ngoal.axis.x = 1\ngoal.axis.y = 0\ngoal.axis.z = 0\n"
        "volume.min.x = -10\nvolume.min.y = -10\nvolume.min.z = -10\n"
        "volume.max.x = 10\nvolume.max.y = 10\nvolume.max.z = 10\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& body) {
    const auto path = (dir_ / name).string();
    std::ofstream(path) << body;
    return path;
  }

  fs::path dir_;
  std::string cfg_;
};

}  // namespace

TEST_F(CheckCliTest, StartFreeGoalInCollisionWithWitness) {
  const CliRun r = run("check " + cfg_ + " --start --goal");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "problem tiny: robot 1 triangles, world 1 triangles")) << r.output;
  EXPECT_TRUE(matches(r.output, "start: free\n")) << r.output;
  EXPECT_TRUE(matches(r.output, "goal: in collision \\(robot triangle 0, obstacle 0 triangle 0\\)")) << r.output;
}

TEST_F(CheckCliTest, PoseAndOutOfBoundsWarning) {
  CliRun r = run("check " + cfg_ + " --pose 4.9 0 0 0 0 0 1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "pose: in collision")) << r.output;
  r = run("check " + cfg_ + " --pose 20 0 0 0 0 0 1");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "warning: pose position \\(20, 0, 0\\) is outside the problem's volume")) << r.output;
  EXPECT_TRUE(matches(r.output, "pose: free")) << r.output;
}

TEST_F(CheckCliTest, PathThroughTheWallCollidesBetweenFreePoses) {
  // Both poses are free; the straight motion between them crosses the wall.
  const std::string path = write("through.path", "0 0 0 0 0 0 1\n8 0 0 0 0 0 1\n");
  CliRun r = run("check " + cfg_ + " --path " + path + " --resolution 0.1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(matches(r.output, "path segment 0-1: in collision \\(robot triangle 0, obstacle 0 triangle 0\\) at t = "))
      << r.output;
  EXPECT_TRUE(matches(r.output, "path: in collision \\(0 of 2 poses, 1 of 1 segments")) << r.output;
  const std::string free_path =
      write("free.path", "0 0 0 0 0 0 1\n-3 2 1 0 0 0.70710678118654757 0.70710678118654757\n");
  r = run("check " + cfg_ + " --path " + free_path);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "path: free \\(2 poses and \\d+ interpolated poses checked\\)")) << r.output;
}

TEST_F(CheckCliTest, BadInputsExitTwoNamingTheFile) {
  struct Case {
    std::string args, pattern;
  };
  std::ofstream(dir_ / "bad.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n";
  const std::string bad_mesh_cfg = write("badmesh.cfg", [&] {
    std::ifstream in(cfg_);
    std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return std::regex_replace(body, std::regex("world.off"), "bad.off");
  }());
  const std::string bad_path = write("bad.path", "0 0 0 0 0 0 1\n1 2 3\n");
  const std::vector<Case> cases = {
      {"check " + (dir_ / "missing.cfg").string() + " --start", "missing.cfg: problem file does not exist"},
      {"check " + bad_mesh_cfg + " --start", "bad.off: OFF file ends after 2 of 3 vertices"},
      {"check " + cfg_ + " --path " + bad_path, "bad.path:2: expected 7 numbers"},
      {"check " + cfg_ + " --path " + (dir_ / "none.path").string(), "none.path: path file does not exist"},
      {"check " + cfg_ + " --pose 0 0 0 0 0 0 2", "--pose: quaternion .* has norm 2"},
      {"check " + cfg_ + " --pose 0 0 0 0 0 1", "--pose expects 7 value"},
      {"check " + cfg_ + " --pose 0 0 nan 0 0 0 1", "is not a finite number"},
      {"check " + cfg_ + " --start --backend nope", "unknown collision backend 'nope'"},
      {"check " + cfg_, "nothing to check"},
      {"check " + cfg_ + " --start --resolution 1", "--resolution applies to --path only"},
      {"check " + cfg_ + " --start --bogus", "unknown option '--bogus'"},
      {"check", "missing argument PROBLEM.cfg"},
  };
  for (const auto& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_TRUE(matches(r.output, c.pattern)) << c.args << "\n" << r.output;
  }
}

// FCL and Bullet are modules: a check on the exact backend maps neither,
// one on an approximate backend opens its own module only.
TEST_F(CheckCliTest, ApproximateBackendsLoadOnlyWhenAsked) {
  using rrrt::test::loaded_libraries;
  const std::string check = "check " + cfg_ + " --start --goal --no-cache";
  const std::string exact = loaded_libraries(check);
  ASSERT_TRUE(matches(exact, "start: free")) << exact;
  EXPECT_FALSE(matches(exact, "libfcl|libBullet|librrrt_fcl|librrrt_bullet")) << exact;
#if RRRT_WITH_FCL
  const std::string fcl = loaded_libraries(check + " --backend fcl");
  EXPECT_TRUE(matches(fcl, "librrrt_fcl") && matches(fcl, "libfcl")) << fcl;
  EXPECT_FALSE(matches(fcl, "libBullet")) << fcl;
#endif
#if RRRT_WITH_BULLET
  const std::string bullet = loaded_libraries(check + " --backend bullet");
  EXPECT_TRUE(matches(bullet, "librrrt_bullet") && matches(bullet, "libBulletCollision")) << bullet;
  EXPECT_FALSE(matches(bullet, "libfcl")) << bullet;
#endif
}

TEST_F(CheckCliTest, MeshInfoPrintsStatisticsAndJson) {
  const std::string box = write("box.off",
                                "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  CliRun r = run("mesh-info " + box);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "triangles: +12 \\(from 6 faces; 6 polygons fan-triangulated\\)")) << r.output;
  EXPECT_TRUE(matches(r.output, "closed: +yes")) << r.output;
  EXPECT_TRUE(matches(r.output, "connected components: +1")) << r.output;
  EXPECT_TRUE(matches(r.output, "bounding box: +min \\(0, 0, 0\\) +max \\(1, 1, 1\\)")) << r.output;
  // The cube is symmetric: every rule puts its centre at (0.5, 0.5, 0.5).
  EXPECT_TRUE(matches(r.output, "robot origin: +\\(0.5, 0.5, 0.5\\) \\(OMPL.app's rule")) << r.output;
  r = run("mesh-info " + box + " --json");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "\"triangles\": 12,")) << r.output;
  EXPECT_TRUE(matches(r.output, "\"closed\": true,")) << r.output;
  EXPECT_TRUE(matches(r.output, "\"robot_origin\": \\[0.5, 0.5, 0.5\\]")) << r.output;
  r = run("mesh-info " + write("bad.obj", "v 0 0 0\nf 1 2 3\n"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(matches(r.output, "bad.obj:2: face index 2 is out of range")) << r.output;
}

TEST(CheckCliShared, OmplAppStartsAndGoalsAreFree) {
  const std::string dir = rrrt::test::omplapp_dir();
  RRRT_REQUIRE_SHARED_FILE(dir + "/alpha-1.5.cfg");
  for (const char* name : {"alpha-1.5", "cubicles"}) {
    const CliRun r = run("check " + dir + "/" + name + ".cfg --start --goal");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(matches(r.output, "start: free\ngoal: free\n")) << r.output;
  }
  const CliRun r = run("check " + dir + "/Easy.cfg --path " + dir + "/Easy.path --quiet");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "path: free \\(40 poses")) << r.output;
}

TEST(CheckCliShared, MeshInfoOnTheAlphaRobot) {
  const std::string dir = rrrt::test::omplapp_dir();
  RRRT_REQUIRE_SHARED_FILE(dir + "/alpha_robot.dae");
  const CliRun r = run("mesh-info " + dir + "/alpha_robot.dae");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "format: +COLLADA \\(assimp\\); 32-bit float coordinates")) << r.output;
  EXPECT_TRUE(matches(r.output, "triangles: +2016\n")) << r.output;
  EXPECT_TRUE(matches(r.output, "duplicate triangles: +1008 \\(1008 flipped\\)")) << r.output;
}

// A thin collision the discrete check misses: a flat robot (the triangle in
// its body plane x = 0, y in [-1/3, 2/3]) translates along x through a
// zero-thickness wall x = 0.3001 + 1e-5 y: they meet only while the robot's
// x is within [0.3001 - 3.4e-6, 0.3001 + 6.7e-6], between two sampled poses
// (an untilted wall would touch at one parameter only, which certification
// reports as a graze, "not certified").
TEST_F(CheckCliTest, CertifyRefusesAThinCollisionTheDiscreteCheckMisses) {
  write("flat.obj", "v 0 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
  write("thin.off", "OFF\n3 1 0\n0.3 -10 -10\n0.3002 10 -10\n0.3001 0 10\n3 0 1 2\n");
  std::ifstream in(cfg_);
  std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  body.replace(body.find("robot.obj"), 9, "flat.obj");
  body.replace(body.find("world.off"), 9, "thin.off");
  const std::string cfg = write("thin.cfg", body);
  const std::string path = write("thin.path", "-1 0 0 0 0 0 1\n1 0 0 0 0 0 1\n");

  expect_run("check " + cfg + " --path " + path + " --resolution 0.01", 0,
             "path: free");  // the discrete check passes it
  const CliRun r =
      expect_run("check " + cfg + " --path " + path + " --certify", 1, "path: collides at segment 0-1, s = 0\\.6500");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("--pose ([^)]+)\\)"))) << r.output;
  // The pose it names collides (or touches: touching is collision).
  expect_run("check " + cfg + " --pose " + m[1].str(), 0, "pose: in collision");
  // Moved off the wall, the same motion certifies.
  const std::string clear = write("clear.path", "-1 0 0 0 0 0 1\n0.2 0 0 0 0 0 1\n");
  expect_run("check " + cfg + " --path " + clear + " --certify", 0,
             "path: certified \\(every segment proven collision-free");
}

TEST_F(CheckCliTest, CertifyBadPathFilesExitTwo) {
  const std::string check = "check " + cfg_ + " --path ";
  expect_run(check + write("six.path", "0 0 0 0 0 1\n") + " --certify", 2, "six\\.path:1:");
  expect_run(check + write("none.path", "# nothing\n") + " --certify", 2, "none\\.path");
  expect_run("check " + cfg_ + " --certify --start", 2, "--certify applies to --path only");
  // One pose: nothing to certify, a defined negative outcome.
  expect_run(check + write("one.path", "0 0 0 0 0 0 1\n") + " --certify", 1,
             "not certified: a path needs at least 2 poses");
}

TEST(CheckCliShared, SharedSamplePathsCertify) {
  RRRT_REQUIRE_SHARED_FILE(rrrt::test::omplapp_dir() + "/alpha-1.5.path");
  const auto paths = rrrt::test::omplapp_files(".path");
  EXPECT_EQ(paths.size(), 4u);  // alpha-1.5, cubicles, Easy, Twistycool
  for (const auto& path : paths) {
    const fs::path cfg = path.parent_path() / (path.stem().string() + ".cfg");
    expect_run("check " + cfg.string() + " --path " + path.string() + " --certify --quiet", 0, "path: certified");
  }
}

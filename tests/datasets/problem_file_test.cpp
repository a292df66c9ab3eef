#include "datasets/problem_file.h"

#include "geometry/input_error.h"
#include "support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;
using rrrt::datasets::read_problem;

namespace {

class ProblemFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rrrt_problem_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ofstream(dir_ / "robot.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir_ / "world.obj") << "v 0 0 5\nv 1 0 5\nv 0 1 5\nf 1 2 3\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& body) {
    const auto path = (dir_ / "p.cfg").string();
    std::ofstream(path) << body;
    return path;
  }

  static std::string valid_body() {
    return "[problem]\nname = tiny\nrobot = robot.obj\nworld = world.obj\n"
           "start.x = 1\nstart.y = 2\nstart.z = 3\nstart.theta = 1.5707963267948966\n"
           "start.axis.x = 0\nstart.axis.y = 0\nstart.axis.z = 2\n"
           "goal.x = 4\ngoal.y = 5\ngoal.z = 6\ngoal.theta = 0\ngoal.axis.x = 1\ngoal.axis.y = 0\ngoal.axis.z = 0\n"
           "volume.min.x = -10\nvolume.min.y = -10\nvolume.min.z = -10\n"
           "volume.max.x = 10\nvolume.max.y = 10\nvolume.max.z = 10\n"
           "[benchmark]\ntime_limit = 12.5\n";
  }

  void expect_error(const std::string& body, const std::string& pattern) {
    const std::string path = write(body);
    try {
      read_problem(path);
      FAIL() << "expected an InputError matching " << pattern;
    } catch (const rrrt::InputError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what();
      EXPECT_NE(std::string(e.what()).find("p.cfg"), std::string::npos) << e.what();
    }
  }

  fs::path dir_;
};

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST_F(ProblemFileTest, ReadsPosesBoundsAndResolvesMeshes) {
  const auto p = read_problem(write(valid_body()));
  EXPECT_EQ(p.name, "tiny");
  EXPECT_EQ(fs::path(p.robot_mesh), dir_ / "robot.obj");
  EXPECT_EQ(p.start.translation, Eigen::Vector3d(1, 2, 3));
  // 90 degrees about +z (axis given non-unit): x maps to y.
  EXPECT_LT((p.start.rotation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_EQ(p.bounds.min, Eigen::Vector3d(-10, -10, -10));
  ASSERT_TRUE(p.time_limit.has_value());
  EXPECT_EQ(*p.time_limit, 12.5);
  EXPECT_EQ(p.robot_origin, "mean");
}

TEST_F(ProblemFileTest, RoundTripsThroughWriteProblem) {
  auto p = read_problem(write(valid_body()));
  const auto out = (dir_ / "q.cfg").string();
  rrrt::datasets::write_problem(p, out);
  const auto q = read_problem(out);
  EXPECT_LT((q.start.translation - p.start.translation).norm(), 1e-12);
  EXPECT_LT(q.start.rotation.angularDistance(p.start.rotation), 1e-12);
  EXPECT_EQ(q.bounds.max, p.bounds.max);
  EXPECT_FALSE(fs::exists(out + ".tmp"));
}

TEST_F(ProblemFileTest, RejectsMissingKey) {
  expect_error(replace(valid_body(), "goal.z = 6\n", ""), "missing key 'goal.z' in \\[problem\\]");
}

TEST_F(ProblemFileTest, RejectsNonNumericAndNonFinite) {
  expect_error(replace(valid_body(), "start.y = 2", "start.y = two"), "p.cfg:6: key 'start.y': 'two' is not a number");
  expect_error(replace(valid_body(), "start.y = 2", "start.y = nan"), "'nan' is not a finite number");
  expect_error(replace(valid_body(), "start.y = 2", "start.y = inf"), "'inf' is not a finite number");
}

TEST_F(ProblemFileTest, RejectsZeroAxis) {
  expect_error(replace(valid_body(), "start.axis.z = 2", "start.axis.z = 0"), "rotation axis is zero");
}

TEST_F(ProblemFileTest, RejectsInvertedBounds) {
  expect_error(replace(valid_body(), "volume.min.y = -10", "volume.min.y = 11"), "volume.min.y > volume.max.y");
}

TEST_F(ProblemFileTest, RejectsMissingMeshAndFile) {
  expect_error(replace(valid_body(), "robot = robot.obj", "robot = nothere.obj"),
               "mesh file '.*nothere.obj' does not exist");
  EXPECT_THROW(read_problem((dir_ / "absent.cfg").string()), rrrt::InputError);
}

TEST_F(ProblemFileTest, RejectsMalformedLines) {
  expect_error("[problem\n", "p.cfg:1: malformed section header");
  expect_error("[problem]\njust words\n", "p.cfg:2: malformed line");
  expect_error(valid_body() + "[problem]\nname = again\n", "key 'name' given twice");
  expect_error(replace(valid_body(), "time_limit = 12.5", "time_limit = -1"), "expected a positive number of seconds");
}

TEST(ProblemFileShared, ReadsEveryOmplAppProblem) {
  const std::string dir = rrrt::test::omplapp_dir();
  RRRT_REQUIRE_SHARED_FILE(dir + "/alpha-1.5.cfg");
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".cfg") continue;
    const auto p = read_problem(entry.path().string());
    EXPECT_TRUE(p.bounds.contains(p.start.translation)) << entry.path();
    EXPECT_TRUE(p.bounds.contains(p.goal.translation)) << entry.path();
    ++count;
  }
  EXPECT_EQ(count, 7);
}

// Regressions of the bad-input corpus (tests/bad_inputs): strtod's ERANGE
// flags overflow (rejected, named as such) and underflow (a valid tiny
// value, once wrongly rejected as "not a number"); mesh paths are
// normalized; a folder named as a mesh is called a folder.
TEST_F(ProblemFileTest, OverflowIsRejectedUnderflowIsAValue) {
  expect_error(replace(valid_body(), "start.y = 2", "start.y = 1e999"), "'1e999' is beyond the range of a double");
  expect_error(replace(valid_body(), "start.y = 2", "start.y = -1e999"), "'-1e999' is beyond the range of a double");
  const auto p = read_problem(write(replace(valid_body(), "start.y = 2", "start.y = 1e-320")));
  EXPECT_EQ(p.start.translation.y(), 1e-320);
}

TEST_F(ProblemFileTest, MeshPathsAreNormalizedAndFoldersNamed) {
  fs::create_directories(dir_ / "sub");
  const auto p = read_problem(write(replace(valid_body(), "robot = robot.obj", "robot = sub/../robot.obj")));
  EXPECT_EQ(p.robot_mesh, (dir_ / "robot.obj").string());
  expect_error(replace(valid_body(), "robot = robot.obj", "robot = sub"), "'.*sub' is not a regular file");
}

// OMPL.app's [planner] section is a list of planner instances (its
// benchmark/example_complex.cfg repeats "rrtconnect=" and
// "rrtconnect.range="): repeats load there, in order, and are written back.
TEST_F(ProblemFileTest, AcceptsRepeatedPlannerKeysInOrder) {
  const std::string body = valid_body() +
                           "[planner]\nrrtconnect.range=50\nrrtconnect=\nrrtconnect.range=100\n"
                           "rrtconnect=\nrrtconnect.name=wide\nrrtconnect.range=200\nkpiece=\n";
  const auto p = read_problem(write(body));
  const std::vector<std::pair<std::string, std::string>> expected = {{"rrtconnect.range", "50"},
                                                                     {"rrtconnect", ""},
                                                                     {"rrtconnect.range", "100"},
                                                                     {"rrtconnect", ""},
                                                                     {"rrtconnect.name", "wide"},
                                                                     {"rrtconnect.range", "200"},
                                                                     {"kpiece", ""}};
  EXPECT_EQ(p.planner_entries, expected);
  EXPECT_EQ(p.sections.at("planner").at("rrtconnect.range"), "200");  // the map keeps the last value

  const auto copy = (dir_ / "copy.cfg").string();
  rrrt::datasets::write_problem(p, copy);
  EXPECT_EQ(read_problem(copy).planner_entries, expected);
}

TEST_F(ProblemFileTest, StillRefusesRepeatedKeysOutsidePlanner) {
  expect_error(valid_body() + "[planner]\nrrt=\nrrt=\n[problem]\nstart.x = 2\n",
               "p.cfg:31: key 'start.x' given twice in \\[problem\\] \\(first on line 5\\)");
  expect_error(valid_body() + "time_limit = 3\n", "key 'time_limit' given twice in \\[benchmark\\]");
}

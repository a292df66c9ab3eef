#include "datasets/problem_scene.h"

#include "geometry/input_error.h"
#include "support/shared_data.h"

#include <gtest/gtest.h>
#include <tuple>
#include <vector>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using rrrt::datasets::load_scene;
using rrrt::datasets::read_problem;
using rrrt::datasets::SceneLoadInfo;

namespace {

class ProblemSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rrrt_scene_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    // The file's vertex mean is (2, 1.5, 0.75); OMPL.app's (assimp's vertices:
    // the face corners, the unused 4th vertex not imported) is (2, 1, 0).
    std::ofstream(dir_ / "robot.obj") << "v 1 0 0\nv 4 0 0\nv 1 3 0\nv 2 3 3\nf 1 2 3\n";
    std::ofstream(dir_ / "world.off") << "OFF\n3 1 0\n0 0 5\n1 0 5\n0 1 5\n3 0 1 2\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string cfg(const std::string& extra) {
    const auto path = (dir_ / "p.cfg").string();
    std::ofstream(path)
        << "[problem]\nrobot = robot.obj\nworld = world.off\n"
           "start.x = 0\nstart.y = 0\nstart.z = 0\nstart.theta = 0\nstart.axis.x = 1\nstart.axis.y = 0\nstart.axis.z = "
           "0\n"
           "goal.x = 1\ngoal.y = 0\ngoal.z = 0\ngoal.theta = 0\ngoal.axis.x = 1\ngoal.axis.y = 0\ngoal.axis.z = 0\n"
           "volume.min.x = -10\nvolume.min.y = -10\nvolume.min.z = -10\n"
           "volume.max.x = 10\nvolume.max.y = 10\nvolume.max.z = 10\n"
        << extra;
    return path;
  }

  fs::path dir_;
};

}  // namespace

#if RRRT_WITH_ASSIMP
TEST_F(ProblemSceneTest, MeanOriginShiftsTheRobotByOmplAppsVertexMean) {
  SceneLoadInfo info;
  const auto scene = load_scene(read_problem(cfg("")), &info);
  EXPECT_EQ(info.robot.vertex_mean, Eigen::Vector3d(2, 1.5, 0.75));  // the file's 4 vertices
  EXPECT_EQ(info.robot_origin, Eigen::Vector3d(2, 1, 0));            // OMPL.app's rule
  EXPECT_EQ(scene.robot.vertices[0], Eigen::Vector3d(-1, -1, 0));
  ASSERT_EQ(scene.obstacles.size(), 1u);
  EXPECT_EQ(scene.obstacles[0].vertices[0], Eigen::Vector3d(0, 0, 5));  // the world stays as read
}

// OMPL.app imports every format through assimp, and what assimp keeps
// depends on the format. Two triangles folded along the edge AB: from OBJ
// (a vertex per face corner, then GenNormals and JoinIdenticalVertices join
// only corners of equal normal) six vertices, A and B twice, mean
// (2A + 2B + C + D) / 6; from OFF assimp 5.2 keeps the file's four shared
// vertices, mean (A + B + C + D) / 4. Only assimp itself gives OMPL.app's
// answer.
TEST_F(ProblemSceneTest, MeanOriginIsWhatAssimpImportsPerFormat) {
  const std::vector<std::tuple<std::string, std::string, Eigen::Vector3d>> cases = {
      {"fold.obj", "v 0 0 0\nv 6 0 0\nv 0 6 0\nv 0 0 6\nf 1 2 3\nf 2 1 4\n", Eigen::Vector3d(2, 1, 1)},
      {"fold.off", "OFF\n4 2 0\n0 0 0\n6 0 0\n0 6 0\n0 0 6\n3 0 1 2\n3 1 0 3\n", Eigen::Vector3d(1.5, 1.5, 1.5)}};
  for (const auto& [name, text, origin] : cases) {
    SCOPED_TRACE(name);
    std::ofstream(dir_ / name) << text;
    auto problem = read_problem(cfg(""));
    problem.robot_mesh = (dir_ / name).string();
    SceneLoadInfo info;
    load_scene(problem, &info);
    EXPECT_EQ(info.robot.vertex_mean, Eigen::Vector3d(1.5, 1.5, 1.5));  // the file's 4 vertices
    EXPECT_EQ(info.robot_origin, origin);
  }
}
#else
TEST_F(ProblemSceneTest, MeanOriginWithoutAssimpIsAClearError) {
  try {
    load_scene(read_problem(cfg("")));
    FAIL() << "expected InputError";
  } catch (const rrrt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot_origin = mean (OMPL.app's vertex mean) needs assimp"),
              std::string::npos)
        << e.what();
  }
  const auto scene = load_scene(read_problem(cfg("[rrrt]\nrobot_origin = mesh\n")));
  EXPECT_EQ(scene.robot.vertices[0], Eigen::Vector3d(1, 0, 0));  // the file's coordinates
}
#endif

TEST_F(ProblemSceneTest, MeshOriginKeepsTheRobotCoordinates) {
  SceneLoadInfo info;
  const auto scene = load_scene(read_problem(cfg("[rrrt]\nrobot_origin = mesh\n")), &info);
  EXPECT_EQ(info.robot_origin, Eigen::Vector3d::Zero());
  EXPECT_EQ(scene.robot.vertices[0], Eigen::Vector3d(1, 0, 0));
}

TEST_F(ProblemSceneTest, BadMeshIsReportedWithItsFile) {
  std::ofstream(dir_ / "world.off") << "OFF\n3 1 0\n0 0 5\n";
  try {
    load_scene(read_problem(cfg("")));
    FAIL() << "expected an InputError";
  } catch (const rrrt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.off"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ends after 1 of 3 vertices"), std::string::npos) << e.what();
  }
}

#if RRRT_WITH_ASSIMP
TEST(ProblemSceneShared, ColladaRobotOriginIsOmplAppsCenter) {
  // cubicles' start rotation is the identity and its start position is the
  // robot's center to 2 decimals: the origin rule is OMPL.app's.
  const std::string dir = rrrt::test::omplapp_dir();
  RRRT_REQUIRE_SHARED_FILE(dir + "/cubicles.cfg");
  SceneLoadInfo info;
  const auto problem = read_problem(dir + "/cubicles.cfg");
  load_scene(problem, &info);
  EXPECT_LT((info.robot_origin - problem.start.translation).norm(), 0.01);
  EXPECT_EQ(info.robot.vertex_mean_count, 72u);
}
#endif

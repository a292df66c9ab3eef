// Loading every shared OMPL.app problem through load_scene and the exact
// collision backend: the check that rrrt places robot and world as OMPL.app.
#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;
using rrrt::datasets::load_scene;
using rrrt::datasets::read_problem;

// The check that COLLADA flattening (node transforms, Z_UP rotation) and the
// robot origin match OMPL.app: every shared problem's start and goal are free
// under the exact backend, and so is every pose of the shared sample paths.
// With the origin left at the mesh's coordinates (robot_origin = mesh) the
// alpha puzzle's start collides, so the check can fail.
TEST(ProblemSceneShared, StartAndGoalOfEveryOmplAppProblemAreFree) {
  const std::string dir = rrrt::test::omplapp_dir();
  RRRT_REQUIRE_SHARED_FILE(dir + "/alpha-1.5.cfg");
  int problems = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".cfg") continue;
    const auto problem = read_problem(entry.path().string());
    const auto scene = load_scene(problem);
    const auto backend = rrrt::geometry::make_collision_backend("cgal", scene);
    EXPECT_FALSE(backend->in_collision(problem.start)) << problem.name << " start";
    EXPECT_FALSE(backend->in_collision(problem.goal)) << problem.name << " goal";
    ++problems;
  }
  EXPECT_EQ(problems, 7);
}

TEST(ProblemSceneShared, WrongOriginMakesTheAlphaStartCollide) {
  const std::string dir = rrrt::test::omplapp_dir();
  RRRT_REQUIRE_SHARED_FILE(dir + "/alpha-1.5.cfg");
  auto problem = read_problem(dir + "/alpha-1.5.cfg");
  problem.robot_origin = "mesh";
  const auto backend = rrrt::geometry::make_collision_backend("cgal", load_scene(problem));
  EXPECT_TRUE(backend->in_collision(problem.start));
}

TEST(ProblemSceneShared, EveryPoseOfTheSamplePathsIsFree) {
  const std::string dir = rrrt::test::omplapp_dir();
  RRRT_REQUIRE_SHARED_FILE(dir + "/alpha-1.5.path");
  for (const char* name : {"Easy", "Twistycool", "cubicles", "alpha-1.5"}) {
    const auto problem = read_problem(dir + "/" + name + ".cfg");
    const auto backend = rrrt::geometry::make_collision_backend("cgal", load_scene(problem));
    const auto poses = rrrt::datasets::read_path(dir + "/" + name + ".path");
    int colliding = 0;
    for (const auto& pose : poses) colliding += backend->in_collision(pose) ? 1 : 0;
    EXPECT_EQ(colliding, 0) << name << ": " << colliding << " of " << poses.size() << " poses collide";
  }
}

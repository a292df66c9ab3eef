// The shared OMPL.app problems through the collision backends: start and goal
// are collision-free, and so is every waypoint of the solution paths that
// OMPL.app ships (found valid by OMPL with FCL).
#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using namespace rrrt;

const char* const kProblems[] = {"Abstract", "Easy", "Twistycool", "alpha-1.0", "alpha-1.5", "bugtrap", "cubicles"};

class OmplAppCollision : public ::testing::TestWithParam<const char*> {};

TEST_P(OmplAppCollision, StartGoalAndShippedPathAreFree) {
  const std::string cfg = test::omplapp_dir() + "/" + GetParam() + ".cfg";
  RRRT_REQUIRE_SHARED_FILE(cfg);
  const datasets::Problem problem = datasets::read_problem(cfg);
  const geometry::Scene scene = datasets::load_scene(problem);
  const std::string path_file = test::omplapp_dir() + "/" + GetParam() + ".path";
  std::vector<geometry::Pose> path;
  if (std::filesystem::exists(path_file)) path = datasets::read_path(path_file);
  for (const auto& name : geometry::collision_backend_names()) {
    const auto backend = geometry::make_collision_backend(name, scene);
    geometry::CollisionResult r;
    backend->collide(problem.start, geometry::CollisionRequest{}, r);
    EXPECT_FALSE(r.in_collision) << name << ": start";
    EXPECT_EQ(r.status, geometry::QueryStatus::Decided);
    backend->collide(problem.goal, geometry::CollisionRequest{}, r);
    EXPECT_FALSE(r.in_collision) << name << ": goal";
    for (std::size_t i = 0; i < path.size(); ++i) EXPECT_FALSE(backend->in_collision(path[i])) << name << ": waypoint " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Shared, OmplAppCollision, ::testing::ValuesIn(kProblems),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-' || c == '.') c = '_';
                           return n;
                         });

}  // namespace

// rrrt pd on a cube pushed into a slab: PD_g is the translational depth.
#include "datasets/problem_file.h"
#include "geometry/mesh_io.h"
#include "support/cli_run.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <regex>

namespace fs = std::filesystem;
using rrrt::test::run_rrrt;

namespace {

class PdCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rrrt_pd_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    rrrt::geometry::write_mesh(rrrt::test::box_mesh(Eigen::Vector3d(-0.5, -0.5, -0.5), Eigen::Vector3d(0.5, 0.5, 0.5)),
                               (dir_ / "cube.obj").string());
    rrrt::geometry::write_mesh(rrrt::test::box_mesh(Eigen::Vector3d(-4, -4, -1), Eigen::Vector3d(4, 4, 0)),
                               (dir_ / "slab.obj").string());
    rrrt::datasets::Problem p;
    p.name = "slab";
    p.robot_mesh = "cube.obj";
    p.world_mesh = "slab.obj";
    p.start = rrrt::geometry::Pose(Eigen::Vector3d(0, 0, 2), Eigen::Quaterniond::Identity());
    p.goal = rrrt::geometry::Pose(Eigen::Vector3d(1, 0, 2), Eigen::Quaterniond::Identity());
    p.bounds.min = Eigen::Vector3d(-5, -5, -5);
    p.bounds.max = Eigen::Vector3d(5, 5, 5);
    p.sections["rrrt"]["robot_origin"] = "mesh";
    rrrt::datasets::write_problem(p, cfg());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string cfg() const { return (dir_ / "slab.cfg").string(); }
  fs::path dir_;
};

double pd_value(const std::string& output) {
  std::smatch m;
  const std::regex re("PD_g \\(DISP\\): +([0-9.eE+-]+)");
  return std::regex_search(output, m, re) ? std::stod(m[1]) : -1;
}

}  // namespace

TEST_F(PdCommand, CubeInSlabGivesTheTranslationalDepth) {
  for (const char* strategy : {"qp", "random"}) {
    const auto r =
        run_rrrt("pd " + cfg() + " --pose 0.3 0.1 0.3 0 0 0 1 --guess 0.3 0.1 1.5 0 0 0 1 --strategy " + strategy);
    ASSERT_EQ(r.status, 0) << r.output;
    const double pd = pd_value(r.output);
    EXPECT_GE(pd, 0.2 - 1e-12) << r.output;
    EXPECT_LT(pd, 0.2 + 5e-3) << r.output;
  }
  // Without a guess, one is searched around the pose (with some rotation):
  // the retraction is local, so the value lies between the true depth and
  // the guess's distance.
  const auto searched = run_rrrt("pd " + cfg() + " --pose 0 0 0.3 0 0 0 1");
  ASSERT_EQ(searched.status, 0) << searched.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(searched.output, m, std::regex("\\(DISP ([0-9.eE+-]+)\\)"))) << searched.output;
  EXPECT_GE(pd_value(searched.output), 0.2 - 1e-12) << searched.output;
  EXPECT_LE(pd_value(searched.output), std::stod(m[1])) << searched.output;
}

TEST_F(PdCommand, FreePoseAndBadInput) {
  const auto free = run_rrrt("pd " + cfg() + " --pose 0 0 2 0 0 0 1");
  EXPECT_EQ(free.status, 0) << free.output;
  EXPECT_NE(free.output.find("PD_g = 0"), std::string::npos) << free.output;
  const auto missing = run_rrrt("pd " + cfg());
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("--pose"), std::string::npos) << missing.output;
  const auto bad_guess = run_rrrt("pd " + cfg() + " --pose 0 0 0.3 0 0 0 1 --guess 0 0 0 0 0 0 1");
  EXPECT_EQ(bad_guess.status, 2) << bad_guess.output;
  EXPECT_NE(bad_guess.output.find("--guess"), std::string::npos) << bad_guess.output;
  const auto bad_strategy = run_rrrt("pd " + cfg() + " --pose 0 0 0.3 0 0 0 1 --strategy magic");
  EXPECT_EQ(bad_strategy.status, 2) << bad_strategy.output;
}

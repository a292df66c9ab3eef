#include "datasets/path_file.h"

#include "geometry/input_error.h"
#include "support/shared_data.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;
using rrrt::datasets::read_path;
using rrrt::datasets::write_path;
using rrrt::geometry::Pose;

namespace {

class PathFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rrrt_path_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& body) {
    const auto path = (dir_ / "p.path").string();
    std::ofstream(path) << body;
    return path;
  }

  void expect_error(const std::string& body, const std::string& pattern) {
    const std::string path = write(body);
    try {
      read_path(path);
      ADD_FAILURE() << "expected an InputError matching " << pattern;
    } catch (const rrrt::InputError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what();
      EXPECT_NE(std::string(e.what()).find("p.path"), std::string::npos) << e.what();
    }
  }

  fs::path dir_;
};

}  // namespace

TEST_F(PathFileTest, RoundTripsBitExactly) {
  std::vector<Pose> poses;
  poses.emplace_back(Eigen::Vector3d(0.1, -2.0 / 3.0, 1e6 + 0.3), Eigen::Quaterniond(0.3, 0.1, -0.5, 0.7).normalized());
  poses.emplace_back(Eigen::Vector3d(270, 160, -200), Eigen::Quaterniond::Identity());
  const std::string path = (dir_ / "out.path").string();
  write_path(poses, path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const auto back = read_path(path);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].translation, poses[i].translation);
    // Normalizing an already-normalized quaternion may move it by an ulp.
    EXPECT_LT((back[i].rotation.coeffs() - poses[i].rotation.coeffs()).norm(), 1e-15);
  }
}

TEST_F(PathFileTest, ReadsOmplOrderWithWLastSkippingBlankAndCommentLines) {
  const auto poses =
      read_path(write("# x y z qx qy qz qw\n\n1 2 3 0 0 0.70710678118654757 0.70710678118654757\n  \n4 5 6 0 0 0 1"));
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].translation, Eigen::Vector3d(1, 2, 3));
  // 90 degrees about z: x goes to y.
  EXPECT_LT((poses[0].rotation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_EQ(poses[1].rotation.w(), 1.0);
}

TEST_F(PathFileTest, NormalizesWithinToleranceAndRejectsBeyond) {
  const auto poses = read_path(write("0 0 0 0 0 0 1.0000005\n"));
  EXPECT_NEAR(poses[0].rotation.norm(), 1.0, 1e-15);
  expect_error("0 0 0 0 0 0.7071 0.7071\n", ":1: quaternion .* has norm 0.99999.* \\(expected 1 within 1e-6\\)");
  expect_error("0 0 0 0 0 0 0\n", "has norm 0 ");
}

TEST_F(PathFileTest, RejectsBadLines) {
  expect_error("0 0 0 0 0 0 1\n1 2 3 0 0 0\n", ":2: expected 7 numbers \\(x y z qx qy qz qw\\), found 6");
  expect_error("0 0 0 0 0 0 1 5\n", ":1: expected 7 numbers.*found 8");
  expect_error("0 0 nan 0 0 0 1\n", ":1: column z: 'nan' is not a finite number");
  expect_error("0 0 0 0 0 0 inf\n", "column qw: 'inf'");
  expect_error("0 0 1e999 0 0 0 1\n", "column z: '1e999'");
  expect_error("0 0 0 0 0 0 1x\n", "column qw: '1x'");
  expect_error("", "no poses");
  expect_error("# only a comment\n\n", "no poses");
  EXPECT_THROW(read_path((dir_ / "missing.path").string()), rrrt::InputError);
}

TEST(PathFileShared, ReadsTheSharedPaths) {
  const std::string dir = rrrt::test::omplapp_dir();
  RRRT_REQUIRE_SHARED_FILE(dir + "/Easy.path");
  EXPECT_EQ(read_path(dir + "/Easy.path").size(), 40u);
  EXPECT_EQ(read_path(dir + "/Twistycool.path").size(), 35u);
  EXPECT_EQ(read_path(dir + "/cubicles.path").size(), 211u);
  EXPECT_EQ(read_path(dir + "/alpha-1.5.path").size(), 103u);
}

// Regression (bad-input corpus): a subnormal value is a value; strtod's
// ERANGE for underflow once rejected it as "not a finite number".
TEST_F(PathFileTest, SubnormalValuesAreRead) {
  const auto poses = read_path(write("1e-320 0 0 0 0 0 1\n"));
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].translation.x(), 1e-320);
}

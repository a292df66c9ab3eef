// The animation's schedule: constant speed in the given length measure,
// growth replayed by insertion time, prefixes that stay trees.
#include "render/animation.h"
#include "render/planning_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using rrrt::geometry::Pose;
using rrrt::render::animation_frames;
using rrrt::render::AnimationFrame;
using rrrt::render::TreeDrawing;

Pose at(double x) { return Pose(Eigen::Vector3d(x, 0, 0), Eigen::Quaterniond::Identity()); }

TreeDrawing tree_with_times(const std::vector<double>& times) {
  TreeDrawing t;
  for (std::size_t i = 0; i < times.size(); ++i) {
    TreeDrawing::Node n;
    n.pose = at(static_cast<double>(i));
    n.parent = i == 0 ? -1 : static_cast<int>(i) - 1;
    n.time = times[i];
    t.nodes.push_back(n);
  }
  return t;
}

TEST(AnimationFrames, ConstantSpeedInTheGivenLengths) {
  // Two segments of equal x extent, the second three times as long in the
  // measure: it takes three quarters of the frames.
  const std::vector<Pose> path = {at(0), at(1), at(2)};
  const auto frames = animation_frames(path, {0.0, 1.0, 4.0}, std::nullopt, {9, false});
  ASSERT_EQ(frames.size(), 9u);
  EXPECT_DOUBLE_EQ(frames.front().robot->translation.x(), 0.0);
  EXPECT_DOUBLE_EQ(frames.back().robot->translation.x(), 2.0);
  // Frame 2 of 9 sits at length 1 (the first waypoint); frame 5 at length 2.5,
  // half way along the second segment.
  EXPECT_NEAR(frames[2].robot->translation.x(), 1.0, 1e-12);
  EXPECT_NEAR(frames[5].robot->translation.x(), 1.5, 1e-12);
  for (const AnimationFrame& f : frames) EXPECT_TRUE(f.show_path);
  EXPECT_DOUBLE_EQ(frames.front().progress, 0.0);
  EXPECT_DOUBLE_EQ(frames.back().progress, 1.0);
}

TEST(AnimationFrames, GrowthFirstThenMotion) {
  const TreeDrawing tree = tree_with_times({0.0, 0.1, 0.5, 0.4, 1.0});
  const auto frames = animation_frames({at(0), at(1)}, {0.0, 1.0}, tree, {10, true});
  ASSERT_EQ(frames.size(), 10u);
  std::size_t previous = 0;
  for (int i = 0; i < 5; ++i) {
    EXPECT_FALSE(frames[i].robot) << i;
    EXPECT_FALSE(frames[i].show_path) << i;
    EXPECT_GE(frames[i].tree_nodes, previous) << i;
    previous = frames[i].tree_nodes;
  }
  // At replay time 0.4 node 3 (time 0.4) waits for node 2 (time 0.5).
  EXPECT_EQ(frames[1].tree_nodes, 2u);
  EXPECT_EQ(frames[4].tree_nodes, 5u);
  for (int i = 5; i < 10; ++i) {
    ASSERT_TRUE(frames[i].robot) << i;
    EXPECT_EQ(frames[i].tree_nodes, 5u) << i;
  }
  EXPECT_DOUBLE_EQ(frames[5].robot->translation.x(), 0.0);
  EXPECT_DOUBLE_EQ(frames[9].robot->translation.x(), 1.0);
}

TEST(AnimationFrames, TreeAloneGrowsInEveryFrame) {
  const auto frames = animation_frames({}, {}, tree_with_times({0, 1, 2, 3}), {4, true});
  ASSERT_EQ(frames.size(), 4u);
  // Replay times 0.75, 1.5, 2.25, 3 of the last insertion at 3.
  EXPECT_EQ(frames[0].tree_nodes, 1u);
  EXPECT_EQ(frames[1].tree_nodes, 2u);
  EXPECT_EQ(frames[3].tree_nodes, 4u);
}

TEST(AnimationFrames, RejectsWhatCannotMove) {
  EXPECT_THROW(animation_frames({}, {}, std::nullopt, {10, true}), std::invalid_argument);
  EXPECT_THROW(animation_frames({at(0), at(1)}, {0.0}, std::nullopt, {10, false}), std::invalid_argument);
  EXPECT_THROW(animation_frames({at(0), at(1)}, {0.0, 1.0}, std::nullopt, {0, false}), std::invalid_argument);
}

TEST(AnimationFrames, OneFrameSitsAtTheGoal) {
  const auto frames = animation_frames({at(0), at(3)}, {0.0, 3.0}, std::nullopt, {1, false});
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_DOUBLE_EQ(frames[0].robot->translation.x(), 3.0);
}

TEST(PoseAtLength, InterpolatesAndClamps) {
  const std::vector<Pose> path = {
      at(0), Pose(Eigen::Vector3d(2, 0, 0), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())))};
  const Pose mid = rrrt::render::pose_at_length(path, {0.0, 4.0}, 2.0);
  EXPECT_NEAR(mid.translation.x(), 1.0, 1e-12);
  EXPECT_NEAR(mid.rotation.angularDistance(Eigen::Quaterniond::Identity()), M_PI / 4, 1e-12);
  EXPECT_DOUBLE_EQ(rrrt::render::pose_at_length(path, {0.0, 4.0}, -1.0).translation.x(), 0.0);
  EXPECT_DOUBLE_EQ(rrrt::render::pose_at_length(path, {0.0, 4.0}, 9.0).translation.x(), 2.0);
  EXPECT_THROW(rrrt::render::pose_at_length(path, {0.0}, 1.0), std::invalid_argument);
}

TEST(TreePrefix, KeepsTheFirstNodes) {
  const TreeDrawing t = tree_with_times({0, 1, 2});
  EXPECT_EQ(rrrt::render::tree_prefix(t, 2).nodes.size(), 2u);
  EXPECT_EQ(rrrt::render::tree_prefix(t, 9).nodes.size(), 3u);
}

}  // namespace

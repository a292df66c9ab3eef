// Planner data -> RenderScene, and figures rendered from it.
#include "render/planning_figure.h"

#include "render/render_meshes.h"
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace rrrt::render {
namespace {

using Eigen::Vector3d;
using geometry::Pose;

constexpr double kPi = 3.14159265358979323846;

Pose at(double x, double y, double z) { return Pose(Vector3d(x, y, z), Eigen::Quaterniond::Identity()); }

TEST(PosesAlongPath, EvenlySpacedByTranslation) {
  const auto g = poses_along_path({at(0, 0, 0), at(1, 0, 0), at(1, 3, 0)}, 3, 1.0);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_TRUE(g[0].translation.isApprox(Vector3d(1, 0, 0)));
  EXPECT_TRUE(g[1].translation.isApprox(Vector3d(1, 1, 0)));
  EXPECT_TRUE(g[2].translation.isApprox(Vector3d(1, 2, 0)));
}

TEST(PosesAlongPath, RotationCountsTimesRadius) {
  // Pure rotation by pi/2 about z: ghosts at equal angles (slerp).
  const Pose b(Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Vector3d::UnitZ())));
  const auto g = poses_along_path({at(0, 0, 0), b}, 2, 2.0);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_NEAR(Pose::rotation_angle_between(at(0, 0, 0), g[0]), kPi / 6, 1e-12);
  EXPECT_NEAR(Pose::rotation_angle_between(at(0, 0, 0), g[1]), kPi / 3, 1e-12);
  EXPECT_NEAR(g[0].rotation.norm(), 1.0, 1e-15);
}

TEST(PosesAlongPath, DegenerateInputs) {
  EXPECT_TRUE(poses_along_path({at(0, 0, 0)}, 3, 1).empty());
  EXPECT_TRUE(poses_along_path({at(0, 0, 0), at(1, 0, 0)}, 0, 1).empty());
  const auto still = poses_along_path({at(2, 0, 0), at(2, 0, 0)}, 2, 1);
  ASSERT_EQ(still.size(), 2u);
  EXPECT_EQ(still[1].translation, Vector3d(2, 0, 0));
}

TreeDrawing small_tree() {
  TreeDrawing t;
  t.nodes.push_back({at(0, 0, 0), -1, kTagFreeSample, 0.0});
  t.nodes.push_back({at(1, 0, 0), 0, kTagContact, 1.0});
  t.nodes.push_back({at(1, 1, 0), 1, kTagRetracted, 2.0});
  t.nodes.push_back({at(0, 1, 0), 0, kTagEnhancement, 4.0});
  return t;
}

TEST(PlanningFigure, BuildsMeshesPathAndTree) {
  const auto robot = test::box(Vector3d(-0.1, -0.1, -0.1), Vector3d(0.1, 0.1, 0.1));
  const std::vector<geometry::TriangleMesh> obstacles = {test::box(Vector3d(2, 2, 2), Vector3d(3, 3, 3)),
                                                         test::box(Vector3d(-3, -3, -3), Vector3d(-2, -2, -2))};
  PlanningFigureData data;
  data.start = at(0, 0, 0);
  data.goal = at(1, 1, 0);
  data.path = {at(0, 0, 0), at(1, 0, 0), at(1, 1, 0)};
  data.tree = small_tree();
  FigureStyle style;
  style.ghosts = 4;
  const RenderScene s = planning_figure(robot, obstacles, data, style);
  ASSERT_EQ(s.meshes.size(), 2u + 2u + 4u);
  for (std::size_t i = 3; i < s.meshes.size(); ++i) EXPECT_EQ(s.meshes[i].mesh, s.meshes[2].mesh) << "robot shared";
  EXPECT_EQ(s.meshes[2].color.r, palette::start.r);
  EXPECT_EQ(s.meshes[3].color.r, palette::goal.r);
  EXPECT_LT(s.meshes[4].color.a, 1.f);  // ghosts translucent by default
  ASSERT_EQ(s.polylines.size(), 1u);
  EXPECT_EQ(s.polylines[0].points.size(), 3u);
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_EQ(s.points[0].positions.size(), 4u);
  ASSERT_EQ(s.segments.size(), 1u);
  EXPECT_EQ(s.segments[0].endpoints.size(), 6u);  // 3 edges
  EXPECT_EQ(s.segments[0].endpoints[4], Vector3d(0, 0, 0));
  EXPECT_EQ(s.segments[0].endpoints[5], Vector3d(0, 1, 0));
  ASSERT_EQ(s.frames.size(), 1u);
  EXPECT_EQ(s.frames[0].frames.size(), 4u);
  EXPECT_NEAR(s.frames[0].frames[0].size, 0.2 * std::sqrt(0.03), 1e-12);  // 0.2 x robot radius
  // Tag colouring.
  EXPECT_EQ(s.points[0].colors[1].r, palette::tag_contact.r);
  EXPECT_EQ(s.points[0].colors[2].b, palette::tag_retracted.b);
  EXPECT_EQ(s.points[0].colors[3].b, palette::tag_enhancement.b);
}

TEST(PlanningFigure, TimeColouringSpansViridis) {
  PlanningFigureData data;
  data.tree = small_tree();
  FigureStyle style;
  style.tree_coloring = TreeColoring::kTime;
  style.frame_size = 0.5;
  const RenderScene s = planning_figure(test::box(Vector3d(-1, -1, -1), Vector3d(1, 1, 1)), {}, data, style);
  const auto& c = s.points[0].colors;
  EXPECT_EQ(c.front().g, viridis(0).g);
  EXPECT_EQ(c.back().g, viridis(1).g);
  EXPECT_EQ(c[2].g, viridis(0.5).g);
  EXPECT_EQ(s.frames[0].frames[0].size, 0.5);
}

TEST(PlanningFigure, RejectsBrokenTree) {
  PlanningFigureData data;
  data.tree = small_tree();
  data.tree->nodes[2].parent = 3;
  EXPECT_THROW(planning_figure(test::box(Vector3d(-1, -1, -1), Vector3d(1, 1, 1)), {}, data), std::invalid_argument);
}

TEST(PlanningFigure, RenderedRobotColoursAndPath) {
  const auto robot = test::box(Vector3d(-0.25, -0.25, -0.25), Vector3d(0.25, 0.25, 0.25));
  PlanningFigureData data;
  data.start = at(-2, 0, 1);
  data.goal = at(2, 1, -1);
  data.path = {*data.start, at(0, 0.5, 1.5), *data.goal};
  FigureStyle style;
  style.ghosts = 0;
  style.path_on_top = false;
  const RenderScene scene =
      planning_figure(robot, {test::box(Vector3d(-3, -2, -2.5), Vector3d(3, 2, -2))}, data, style);
  Camera cam;
  cam.width = 200;
  cam.height = 150;
  cam.supersample = 2;
  CameraView view;
  const Image img = render(scene, cam, view);
  auto px = [&](const Vector3d& p) {
    const Eigen::Vector2d q = view.project(p);
    const std::uint8_t* c = img.pixel(static_cast<int>(q.x()), static_cast<int>(q.y()));
    return std::array<int, 3>{c[0], c[1], c[2]};
  };
  const auto s = px(data.start->translation), g = px(data.goal->translation);
  EXPECT_GT(s[1], s[0] + 40) << "start green";
  EXPECT_GT(g[0], g[2] + 80) << "goal vermillion";
  const auto mid = px(Vector3d(-1, 0.25, 1.25));
  EXPECT_GT(mid[2], mid[0] + 60) << "path blue";
}

}  // namespace
}  // namespace rrrt::render

namespace rrrt::render {
namespace {

TEST(PlanningFigure, ValueColouring) {
  PlanningFigureData data;
  data.tree = small_tree();
  data.node_values = {0.5, 0.0, std::nan(""), 2.0};
  FigureStyle style;
  style.tree_coloring = TreeColoring::kValue;
  const auto robot = test::box(Vector3d(-1, -1, -1), Vector3d(1, 1, 1));
  const RenderScene s = planning_figure(robot, {}, data, style);
  const auto& c = s.points[0].colors;
  EXPECT_EQ(c[0].g, viridis(0.25).g);
  EXPECT_EQ(c[1].g, viridis(0).g);
  EXPECT_EQ(c[2].g, palette::tag_other.g);
  EXPECT_EQ(c[3].g, viridis(1).g);
  data.node_values.pop_back();
  EXPECT_THROW(planning_figure(robot, {}, data, style), std::invalid_argument);
}

}  // namespace
}  // namespace rrrt::render

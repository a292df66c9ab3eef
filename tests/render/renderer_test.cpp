// Offscreen rendering: pixels where the camera sees things, no display needed.
#include "render/renderer.h"

#include "geometry/input_error.h"
#include "geometry/pose.h"
#include "render/render_meshes.h"

#include <gtest/gtest.h>

#include "support/process_maps.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

namespace rrrt::render {
namespace {

using Eigen::Vector3d;

bool osmesa_is_loaded() { return rrrt::test::library_is_mapped("libOSMesa"); }

// No window system: every render test runs with DISPLAY unset. And whether
// OSMesa was loaded before any test drew (it must not be: see
// render/osmesa/osmesa_module.h).
bool osmesa_loaded_at_start = true;
class NoDisplay : public ::testing::Environment {
 public:
  void SetUp() override {
    unsetenv("DISPLAY");
    osmesa_loaded_at_start = osmesa_is_loaded();
  }
};
const auto* const no_display = ::testing::AddGlobalTestEnvironment(new NoDisplay);

struct Rgba {
  int r, g, b, a;
};

Rgba at(const Image& img, int x, int y) {
  const std::uint8_t* p = img.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}
Rgba at(const Image& img, const Eigen::Vector2d& px) {
  return at(img, static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y())));
}

::testing::AssertionResult is_white(const Rgba& c) {
  if (c.r == 255 && c.g == 255 && c.b == 255 && c.a == 255) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << c.r << "," << c.g << "," << c.b << "," << c.a << ") is not white";
}
std::ostream& operator<<(std::ostream& os, const Rgba& c) {
  return os << "(" << c.r << "," << c.g << "," << c.b << "," << c.a << ")";
}
// The hue families of the palette, robust to shading.
bool greenish(const Rgba& c) { return c.g > c.r + 40 && c.g > c.b + 20; }
bool orangeish(const Rgba& c) { return c.r > c.g + 40 && c.r > c.b + 80; }
bool blueish(const Rgba& c) { return c.b > c.r + 60 && c.b > c.g + 20; }
bool neutral_grey(const Rgba& c) {
  return std::abs(c.r - c.g) < 25 && std::abs(c.g - c.b) < 30 && c.r < 245 && c.r > 40 && c.a == 255;
}

MeshInstance obstacle_box() {
  MeshInstance m;
  m.mesh = test::shared_box(Vector3d(-1, -1, -1), Vector3d(1, 1, 1));
  m.color = palette::obstacle;
  return m;
}

Camera small_camera() {
  Camera c;
  c.width = 160;
  c.height = 120;
  c.supersample = 2;
  return c;
}

TEST(Renderer, BackgroundWhereNothingIsAndObstacleWhereSeen) {
  RenderScene scene;
  scene.meshes.push_back(obstacle_box());
  CameraView view;
  const Image img = render(scene, small_camera(), view);
  ASSERT_EQ(img.width, 160);
  ASSERT_EQ(img.height, 120);
  EXPECT_TRUE(is_white(at(img, 0, 0)));
  EXPECT_TRUE(is_white(at(img, 159, 119)));
  EXPECT_TRUE(is_white(at(img, 2, 60)));  // the fit leaves a margin at the sides
  const Rgba centre = at(img, view.project(Vector3d(0, 0, 0)));
  EXPECT_TRUE(neutral_grey(centre)) << centre;
  // Each visible face is lit differently (per-face normals): three shades.
  const Rgba top = at(img, view.project(Vector3d(0, 0, 1)));
  const Rgba side = at(img, view.project(Vector3d(1, 0, 0)));
  EXPECT_NE(top.r, side.r) << top << side;
}

TEST(Renderer, FitFillsTheImage) {
  RenderScene scene;
  scene.meshes.push_back(obstacle_box());
  Camera c = small_camera();
  c.orthographic = true;
  c.margin = 0.1;
  CameraView view;
  render(scene, c, view);
  // The box's projected extent touches the margin on the limiting side.
  double ymin = 1e9, ymax = -1e9, xmin = 1e9, xmax = -1e9;
  for (int i = 0; i < 8; ++i) {
    const Vector3d p((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    const Eigen::Vector2d q = view.project(p);
    xmin = std::min(xmin, q.x());
    xmax = std::max(xmax, q.x());
    ymin = std::min(ymin, q.y());
    ymax = std::max(ymax, q.y());
  }
  const bool height_limited = std::abs(ymin - 6.0) < 1e-6 && std::abs(ymax - 114.0) < 1e-6;
  const bool width_limited = std::abs(xmin - 8.0) < 1e-6 && std::abs(xmax - 152.0) < 1e-6;
  EXPECT_TRUE(height_limited || width_limited) << xmin << " " << xmax << " " << ymin << " " << ymax;
  EXPECT_NEAR(0.5 * (xmin + xmax), 80.0, 1e-6);
  EXPECT_NEAR(0.5 * (ymin + ymax), 60.0, 1e-6);
}

TEST(Renderer, RobotColoursAtStartAndGoalAndPathBetween) {
  // Obstacle below; robot (a small box shared by both instances) at a start
  // pose up-left and a goal pose down-right (asymmetric: catches flips).
  auto robot = test::shared_box(Vector3d(-0.2, -0.2, -0.2), Vector3d(0.2, 0.2, 0.2));
  const geometry::Pose start(Vector3d(-2, -1, 1.5), Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vector3d::UnitZ())));
  const geometry::Pose goal(Vector3d(2, 1.5, -0.5), Eigen::Quaterniond::Identity());
  RenderScene scene;
  MeshInstance floor;
  floor.mesh = test::shared_box(Vector3d(-3, -3, -2), Vector3d(3, 3, -1.6));
  scene.meshes.push_back(floor);
  MeshInstance s{robot, start.matrix(), palette::start};
  MeshInstance g{robot, goal.matrix(), palette::goal};
  scene.meshes.push_back(s);
  scene.meshes.push_back(g);
  Polyline path;
  path.points = {start.translation, Vector3d(0, 0, 2.5), goal.translation};
  path.width_px = 3;
  scene.polylines.push_back(path);

  Camera c = small_camera();
  c.width = 240;
  c.height = 180;
  CameraView view;
  const Image img = render(scene, c, view);
  const Rgba at_start = at(img, view.project(start.translation));
  const Rgba at_goal = at(img, view.project(goal.translation));
  EXPECT_TRUE(greenish(at_start)) << at_start;
  EXPECT_TRUE(orangeish(at_goal)) << at_goal;
  // Along the projected path, away from the robots: the path's blue.
  for (double t : {0.3, 0.5, 0.7}) {
    for (int leg = 0; leg < 2; ++leg) {
      const Vector3d a = path.points[static_cast<std::size_t>(leg)], b = path.points[static_cast<std::size_t>(leg) + 1];
      const Rgba p = at(img, view.project(a + t * (b - a)));
      EXPECT_TRUE(blueish(p)) << "leg " << leg << " t " << t << ": " << p;
    }
  }
  // The floor is seen below the robots.
  EXPECT_TRUE(neutral_grey(at(img, view.project(Vector3d(0, -2.5, -1.6)))))
      << at(img, view.project(Vector3d(0, -2.5, -1.6)));
}

TEST(Renderer, DifferentImageWhenTheCameraMoves) {
  RenderScene scene;
  scene.meshes.push_back(obstacle_box());
  MeshInstance small;
  small.mesh = test::shared_box(Vector3d(1.5, -0.3, -0.3), Vector3d(2.1, 0.3, 0.3));
  small.color = palette::goal;
  scene.meshes.push_back(small);
  Camera a = small_camera(), b = small_camera();
  b.azimuth_deg += 60;
  const Image ia = render(scene, a), ib = render(scene, b);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < ia.rgba.size(); i += 4)
    if (ia.rgba[i] != ib.rgba[i] || ia.rgba[i + 1] != ib.rgba[i + 1] || ia.rgba[i + 2] != ib.rgba[i + 2]) ++differing;
  EXPECT_GT(differing, ia.rgba.size() / 4 / 20);  // more than 5% of pixels
}

TEST(Renderer, RepeatedCallsGiveIdenticalImages) {
  RenderScene scene;
  scene.meshes.push_back(obstacle_box());
  const Image first = render(scene, small_camera());
  for (int i = 0; i < 5; ++i) EXPECT_EQ(render(scene, small_camera()).rgba, first.rgba);
}

TEST(Renderer, LoadsOsmesaOnlyWhenItFirstDraws) {
  EXPECT_FALSE(osmesa_loaded_at_start) << "the process mapped libOSMesa before anything was drawn";
  RenderScene scene;
  scene.meshes.push_back(obstacle_box());
  EXPECT_EQ(render(scene, small_camera()).width, small_camera().width);
  EXPECT_TRUE(osmesa_is_loaded());
}

TEST(Renderer, ConcurrentCallsOnTwoThreadsMatchSequentialOnes) {
  RenderScene scene;
  scene.meshes.push_back(obstacle_box());
  Camera other = small_camera();
  other.azimuth_deg = 120;
  const Image a = render(scene, small_camera()), b = render(scene, other);
  Image ta, tb;
  std::thread t1([&] { ta = render(scene, small_camera()); });
  std::thread t2([&] { tb = render(scene, other); });
  t1.join();
  t2.join();
  EXPECT_EQ(ta.rgba, a.rgba);
  EXPECT_EQ(tb.rgba, b.rgba);
}

TEST(Renderer, TransparentBackground) {
  RenderScene scene;
  scene.meshes.push_back(obstacle_box());
  Camera c = small_camera();
  c.transparent_background = true;
  CameraView view;
  const Image img = render(scene, c, view);
  EXPECT_EQ(at(img, 0, 0).a, 0);
  EXPECT_EQ(at(img, 159, 119).a, 0);
  const Rgba centre = at(img, view.project(Vector3d::Zero()));
  EXPECT_EQ(centre.a, 255);
  EXPECT_TRUE(neutral_grey(centre)) << centre;
  // Antialiased silhouette pixels are partly transparent, never darkened to black.
  int partial = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    const int alpha = img.rgba[i + 3];
    if (alpha > 0 && alpha < 255) {
      ++partial;
      EXPECT_GT(img.rgba[i], 60) << "pixel " << i / 4;
    }
  }
  EXPECT_GT(partial, 20);
}

TEST(Renderer, TranslucentObstacleShowsWhatIsBehind) {
  // A red box hidden inside a larger box: invisible when the outer box is
  // opaque, tinted but visible when it is translucent.
  auto inner = test::shared_box(Vector3d(-0.5, -0.5, -0.5), Vector3d(0.5, 0.5, 0.5));
  RenderScene scene;
  MeshInstance outer = obstacle_box();
  scene.meshes.push_back(outer);
  scene.meshes.push_back({inner, Eigen::Matrix4d::Identity(), palette::goal});
  CameraView view;
  const Image opaque_img = render(scene, small_camera(), view);
  const Rgba opaque = at(opaque_img, view.project(Vector3d::Zero()));
  EXPECT_TRUE(neutral_grey(opaque)) << opaque;
  scene.meshes[0].color = palette::obstacle.with_alpha(0.35f);
  const Image see_through_img = render(scene, small_camera(), view);
  const Rgba see_through = at(see_through_img, view.project(Vector3d::Zero()));
  EXPECT_TRUE(orangeish(see_through)) << see_through;
}

TEST(Renderer, SoupOrientationDoesNotChangeShading) {
  // Two-sided lighting with per-face normals: a soup with every other
  // triangle reversed renders exactly like the consistently oriented box.
  RenderScene a, b;
  a.meshes.push_back(obstacle_box());
  b.meshes.push_back(obstacle_box());
  b.meshes[0].mesh =
      std::make_shared<const geometry::TriangleMesh>(test::box(Vector3d(-1, -1, -1), Vector3d(1, 1, 1), true));
  EXPECT_EQ(render(a, small_camera()).rgba, render(b, small_camera()).rgba);
}

TEST(Renderer, SingleTriangleSeenFromBothSides) {
  RenderScene scene;
  MeshInstance tri;
  tri.mesh = std::make_shared<const geometry::TriangleMesh>(
      test::triangle(Vector3d(-1, -1, 0), Vector3d(1, -1, 0), Vector3d(0, 1, 0)));
  tri.color = palette::start;
  scene.meshes.push_back(tri);
  Camera above = small_camera(), below = small_camera();
  above.elevation_deg = 60;
  below.elevation_deg = -60;
  CameraView va, vb;
  const Image ia = render(scene, above, va), ib = render(scene, below, vb);
  const Vector3d centroid(0, -1.0 / 3.0, 0);
  EXPECT_TRUE(greenish(at(ia, va.project(centroid)))) << at(ia, va.project(centroid));
  EXPECT_TRUE(greenish(at(ib, vb.project(centroid)))) << at(ib, vb.project(centroid));
}

TEST(Renderer, PointsSegmentsAndFramesAreDrawn) {
  RenderScene scene;
  Points pts;
  pts.positions = {Vector3d(-1, 0, 0), Vector3d(1, 0, 0)};
  pts.colors = {palette::goal, palette::start};
  pts.size_px = 9;
  scene.points.push_back(pts);
  Segments seg;
  seg.endpoints = {Vector3d(-1, 0, 0), Vector3d(1, 0, 0)};
  seg.width_px = 3;
  scene.segments.push_back(seg);
  Frames frames;
  frames.frames.push_back({Vector3d(0, 0, 1), Eigen::Matrix3d::Identity(), 0.8});
  frames.width_px = 3;
  scene.frames.push_back(frames);
  Camera c = small_camera();
  c.orthographic = true;
  CameraView view;
  const Image img = render(scene, c, view);
  EXPECT_TRUE(orangeish(at(img, view.project(Vector3d(-1, 0, 0))))) << at(img, view.project(Vector3d(-1, 0, 0)));
  EXPECT_TRUE(greenish(at(img, view.project(Vector3d(1, 0, 0))))) << at(img, view.project(Vector3d(1, 0, 0)));
  const Rgba mid = at(img, view.project(Vector3d(0.2, 0, 0)));
  EXPECT_LT(mid.r, 140) << mid;  // the dark grey edge
  const Rgba zaxis = at(img, view.project(Vector3d(0, 0, 1.6)));
  EXPECT_TRUE(blueish(zaxis)) << zaxis;
  const Rgba xaxis = at(img, view.project(Vector3d(0.6, 0, 1)));
  EXPECT_TRUE(xaxis.r > xaxis.g + 60 && xaxis.r > xaxis.b + 60) << xaxis;
}

TEST(Renderer, OnTopLinesShowThroughSurfaces) {
  RenderScene scene;
  scene.meshes.push_back(obstacle_box());
  Polyline through;
  through.points = {Vector3d(-3, 0, 0), Vector3d(3, 0, 0)};
  through.width_px = 4;
  scene.polylines.push_back(through);
  CameraView view;
  const Image hidden_img = render(scene, small_camera(), view);
  EXPECT_TRUE(neutral_grey(at(hidden_img, view.project(Vector3d::Zero()))));
  scene.polylines[0].on_top = true;
  const Image shown_img = render(scene, small_camera(), view);
  const Rgba shown = at(shown_img, view.project(Vector3d::Zero()));
  EXPECT_TRUE(blueish(shown)) << shown;
}

TEST(Renderer, TilesJoinWithoutSeams) {
  // 1500 px wide at 3x supersampling spans several 682-pixel tiles; a thin
  // line and dots across the tile borders must be unbroken.
  RenderScene scene;
  Polyline line;
  line.points = {Vector3d(-10, 0, 0), Vector3d(10, 0, 0)};
  line.width_px = 2;
  scene.polylines.push_back(line);
  Points dots;
  for (int i = -10; i <= 10; ++i) dots.positions.emplace_back(i, 2, 0);
  dots.size_px = 8;
  scene.points.push_back(dots);
  Camera c;
  c.width = 1500;
  c.height = 90;
  c.supersample = 3;
  c.orthographic = true;
  c.azimuth_deg = -90;  // looking along +y: x to the right
  c.elevation_deg = 0;
  CameraView view;
  const Image img = render(scene, c, view);
  const int y = static_cast<int>(view.project(Vector3d(0, 0, 0)).y());
  const double x0 = view.project(Vector3d(-10, 0, 0)).x(), x1 = view.project(Vector3d(10, 0, 0)).x();
  for (int x = static_cast<int>(x0) + 1; x < static_cast<int>(x1) - 1; ++x)
    ASSERT_TRUE(blueish(at(img, x, y))) << "x " << x << ": " << at(img, x, y);
  // A dot centred on the border between tiles is whole: as wide as the others.
  auto dot_width = [&](const Vector3d& p) {
    const Eigen::Vector2d q = view.project(p);
    int w = 0;
    for (int x = static_cast<int>(q.x()) - 10; x <= static_cast<int>(q.x()) + 10; ++x)
      if (x >= 0 && x < img.width && at(img, x, static_cast<int>(q.y())).r < 128) ++w;
    return w;
  };
  const int reference = dot_width(Vector3d(0, 2, 0));
  EXPECT_GE(reference, 6);
  for (int i = -9; i <= 9; ++i) EXPECT_NEAR(dot_width(Vector3d(i, 2, 0)), reference, 1) << "dot " << i;
}

TEST(Renderer, OutlinesDrawFeatureEdgesDark) {
  RenderScene scene;
  scene.meshes.push_back(obstacle_box());
  scene.meshes[0].outline = true;
  scene.meshes[0].outline_width_px = 3;
  CameraView view;
  const Image img = render(scene, small_camera(), view);
  // The top front edge midpoint is on a crease: drawn in the outline colour.
  const Rgba edge = at(img, view.project(Vector3d(1, 0, 1)));
  EXPECT_LT(edge.r, 90) << edge;
  EXPECT_TRUE(neutral_grey(at(img, view.project(Vector3d(0.5, 0.3, 1))))) << "face interior stays grey";
}

TEST(Renderer, EmptySceneIsBackground) {
  const Image img = render(RenderScene{}, small_camera());
  for (std::size_t i = 0; i < img.rgba.size(); ++i) ASSERT_EQ(img.rgba[i], 255);
}

TEST(Renderer, BadCameraThrowsInputError) {
  RenderScene scene;
  scene.meshes.push_back(obstacle_box());
  Camera c = small_camera();
  c.width = 0;
  EXPECT_THROW(render(scene, c), InputError);
  c = small_camera();
  c.height = max_image_size + 1;
  EXPECT_THROW(render(scene, c), InputError);
  c = small_camera();
  c.supersample = 0;
  EXPECT_THROW(render(scene, c), InputError);
  c = small_camera();
  c.zoom = 0;
  EXPECT_THROW(render(scene, c), InputError);
  c = small_camera();
  c.up = Vector3d::Zero();
  EXPECT_THROW(render(scene, c), InputError);
  try {
    c = small_camera();
    c.width = 20000;
    render(scene, c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("20000x120"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rrrt::render

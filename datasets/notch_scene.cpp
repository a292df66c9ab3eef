#include "datasets/notch_scene.h"

#include "datasets/mesh_builders.h"

#include <cmath>

namespace rrrt::datasets {

namespace {

constexpr double kCorridor = 1.0;    // corridor width (x)
constexpr double kGap = 0.8;         // gap between neighbouring blocks (x)
constexpr double kBlockWidth = 4.6;  // x
constexpr double kBlockDepth = 2.0;  // y
constexpr double kBlockHeight = 7.0;
constexpr double kNotchBottom = 2.5;  // the corridor spans z in [2.5, 7]
constexpr double kPassageZ = 4.5;     // robot origin height in the corridor

// The G outline (scale 1) in a 3 x 3 box, counter-clockwise: a spine on the
// left, a heavy lower bar (the G's bowl and spur), a shorter upper arm.
std::vector<Eigen::Vector2d> g_outline(double scale) {
  const std::vector<Eigen::Vector2d> box = {{0, 0},     {3, 0},     {3, 1.2},   {0.8, 1.2},
                                            {0.8, 2.2}, {2.6, 2.2}, {2.6, 3.0}, {0, 3.0}};
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : box) out.push_back(scale * (p - Eigen::Vector2d(1.5, 1.5)));
  return out;
}

geometry::TriangleMesh notch_block(double centre_x, const std::string& name) {
  const double x0 = centre_x - kBlockWidth / 2, c0 = centre_x - kCorridor / 2, c1 = centre_x + kCorridor / 2,
               x1 = centre_x + kBlockWidth / 2;
  // Two cells across each prong and across the corridor, three along y,
  // two below the corridor and three beside it.
  const std::vector<double> xs = {x0, (x0 + c0) / 2, c0, centre_x, c1, (c1 + x1) / 2, x1};
  const std::vector<double> ys = grid_lines(-kBlockDepth / 2, kBlockDepth / 2, 3);
  const std::vector<double> zs = {0, kNotchBottom / 2, kNotchBottom, 4.0, 5.5, kBlockHeight};
  return cell_solid(
      xs, ys, zs, [](int i, int, int k) { return !((i == 2 || i == 3) && k >= 2); }, name);
}

// Robot axes -> world: outline x -> world y (travel), outline y -> world z
// (up), thickness z -> world x (across the corridor). A 120 degree turn
// about (1, 1, 1); its quaternion (0.5, 0.5, 0.5, 0.5) is exact.
Eigen::Quaterniond standing() { return Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5); }

GeneratedScene build(const SceneParams& params) {
  const double scale = params.at("scale");
  GeneratedScene s;
  s.parameters = params;
  s.robot = extrude_polygon(g_outline(scale), -scale / 2, scale / 2, "notch_robot_G");
  const double pitch = kBlockWidth + kGap;  // block centre spacing
  for (int k = -1; k <= 1; ++k) s.obstacles.push_back(notch_block(k * pitch, "notch_block_" + std::to_string(k + 1)));

  // Robot radius at scale 1 (the bounds must not depend on the scale).
  const double radius = std::sqrt(1.5 * 1.5 + 1.5 * 1.5 + 0.5 * 0.5);
  const double wall_half = pitch + kBlockWidth / 2;
  s.bounds.min = Eigen::Vector3d(-(wall_half - radius), -6.5, radius);
  s.bounds.max = Eigen::Vector3d(wall_half - radius, 6.5, kBlockHeight - radius);

  const Eigen::Quaterniond flat = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond flat_turned(Eigen::AngleAxisd(std::acos(-1.0) / 2, Eigen::Vector3d::UnitZ()));
  s.start = geometry::Pose({-3.0, -5.5, 3.5}, flat);
  s.goal = geometry::Pose({3.0, 5.5, 3.5}, flat_turned);
  const geometry::Pose before({0, -5.5, kPassageZ}, standing());
  const geometry::Pose after({0, 5.5, kPassageZ}, standing());
  s.witness = {s.start, geometry::Pose({-3.0, -5.5, kPassageZ}, standing()), before, after, s.goal};

  const double clearance = (kCorridor - scale) / 2;
  NarrowPassage corridor;
  corridor.description = "middle corridor: plate centred, thickness across the corridor";
  corridor.pose = geometry::Pose({0, 0, kPassageZ}, standing());
  corridor.clearance = clearance;
  // Sideways by twice the clearance: the plate overlaps a corridor wall by
  // one clearance. (The brief's test: 0.05 x corridor width at scale 0.95.)
  corridor.blocked_shifts = {{2 * clearance, 0, 0}, {-2 * clearance, 0, 0}};
  s.passages.push_back(corridor);
  for (int side : {-1, 1}) {
    const double gap_centre = side * (kBlockWidth / 2 + kGap / 2);
    s.blocked_poses.emplace_back("gap between blocks (false passage, 0.8 wide)",
                                 geometry::Pose({gap_centre, 0, kPassageZ}, standing()));
  }
  return s;
}

}  // namespace

SceneGenerator notch_scene_generator() {
  SceneGenerator g;
  g.name = "notch";
  g.summary = "G-shaped plate through one of three notch corridors (paper Fig. 6)";
  g.parameters = {{"scale", 0.80, 0.95, 0.95, "relative; plate thickness = scale, corridor 1 wide",
                   "robot scale (paper Table IV); corridor clearance (1 - scale) / 2 per side"}};
  g.paper = {28, 756, 3};
  g.build = build;
  return g;
}

}  // namespace rrrt::datasets

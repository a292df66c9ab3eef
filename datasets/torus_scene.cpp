#include "datasets/torus_scene.h"

#include "datasets/mesh_builders.h"

#include <algorithm>
#include <cmath>

namespace rrrt::datasets {

namespace {

constexpr double kMinor = 1.0;      // both tori's tube radius
constexpr int kMajorSegments = 72;  // 72 x 20 quads: 2,880 triangles per torus
constexpr int kMinorSegments = 20;
constexpr double kArm = 2.0;        // L arm length
constexpr double kBar = 0.5;        // L bar width
constexpr double kThickness = 0.3;  // L plate thickness
constexpr double kTravelZ = 5.0;    // start below, goal above

std::vector<Eigen::Vector2d> l_outline() {
  const std::vector<Eigen::Vector2d> box = {{0, 0}, {kArm, 0}, {kArm, kBar}, {kBar, kBar}, {kBar, kArm}, {0, kArm}};
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : box) out.push_back(p - Eigen::Vector2d(kArm / 2, kArm / 2));
  return out;
}

// Body -> world in the passage: the L's narrowest direction (1, 1)/sqrt 2
// (perpendicular to its diagonal rim edge) along world y, the other in-plane
// diagonal along world z, the thickness along world x.
Eigen::Quaterniond passage_rotation() {
  Eigen::Matrix3d body;  // columns: body directions
  body.col(0) = Eigen::Vector3d(1, 1, 0).normalized();
  body.col(1) = Eigen::Vector3d(-1, 1, 0).normalized();
  body.col(2) = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d world;  // where they go
  world.col(0) = Eigen::Vector3d::UnitY();
  world.col(1) = Eigen::Vector3d::UnitZ();
  world.col(2) = Eigen::Vector3d::UnitX();
  return Eigen::Quaterniond(Eigen::Matrix3d(world * body.transpose())).normalized();
}

GeneratedScene build(const SceneParams& params) {
  const double clearance = params.at("clearance");
  const double pi = std::acos(-1.0);
  GeneratedScene s;
  s.parameters = params;
  s.robot = extrude_polygon(l_outline(), -kThickness / 2, kThickness / 2, "torus_robot_L");

  // Place the plate in the passage: inner face (max x) at -(1 + clearance),
  // centred along y; the outer corners' distance from the z axis sets R.
  const Eigen::Quaterniond q = passage_rotation();
  double max_x = -1e300, min_y = 1e300, max_y = -1e300, min_z = 1e300, max_z = -1e300;
  for (const auto& p : s.robot.vertices) {
    const Eigen::Vector3d w = q * p;
    max_x = std::max(max_x, w.x());
    min_y = std::min(min_y, w.y());
    max_y = std::max(max_y, w.y());
    min_z = std::min(min_z, w.z());
    max_z = std::max(max_z, w.z());
  }
  const Eigen::Vector3d offset(-(kMinor + clearance) - max_x, -(min_y + max_y) / 2, -(min_z + max_z) / 2);
  double corner = 0;  // largest distance of a robot point from the z axis in the passage
  for (const auto& p : s.robot.vertices) corner = std::max(corner, (q * p + offset).head<2>().norm());
  const double major = kMinor + (corner + clearance) / std::cos(pi / kMajorSegments);

  // A: around the z axis. B: around the world y axis through (R, 0, 0), its
  // major angle 0 at the origin (body x -> world -x) and its minor angle 0
  // pointing at -x there, so B's extreme vertex toward the robot is (-1, 0, 0).
  s.obstacles.push_back(torus(major, kMinor, kMajorSegments, kMinorSegments, geometry::Pose(), "torus_A"));
  Eigen::Matrix3d b_axes;
  b_axes.col(0) = -Eigen::Vector3d::UnitX();
  b_axes.col(1) = Eigen::Vector3d::UnitZ();
  b_axes.col(2) = Eigen::Vector3d::UnitY();
  s.obstacles.push_back(torus(major, kMinor, kMajorSegments, kMinorSegments,
                              geometry::Pose({major, 0, 0}, Eigen::Quaterniond(b_axes)), "torus_B"));

  // Every robot point stays within sqrt(2) * half + radius of the z axis,
  // inside A's faceted outer rim (R + 1) cos(pi / 72): no way around A.
  double radius = 0;
  for (const auto& p : s.robot.vertices) radius = std::max(radius, p.norm());
  const double outer = (major + kMinor) * std::cos(pi / kMajorSegments);
  const double half = std::min(1.4, (outer - radius - 0.05) / std::sqrt(2.0));
  s.bounds.min = Eigen::Vector3d(-half, -half, -kTravelZ - 0.5);
  s.bounds.max = Eigen::Vector3d(half, half, kTravelZ + 0.5);

  const Eigen::Quaterniond start_q(Eigen::AngleAxisd(pi / 2, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond goal_q(Eigen::AngleAxisd(pi / 3, Eigen::Vector3d(1, 1, 0).normalized()));
  s.start = geometry::Pose({0, 0, -kTravelZ}, start_q);
  s.goal = geometry::Pose({0, 0, kTravelZ}, goal_q);
  s.witness = {s.start, geometry::Pose({offset.x(), offset.y(), -kTravelZ}, q),
               geometry::Pose({offset.x(), offset.y(), kTravelZ}, q), s.goal};

  // The plate's extreme points along the annulus are its outer corner (at
  // -y, the L's elbow) and its two arm tips (at +y; the hull edge between
  // them crosses the L's notch, so there is no material between them). Each
  // is tightest when it crosses z = 0, where A's rim is nearest: one probe
  // for the elbow, one for the lower arm tip.
  double tip_z = 1e300;
  for (const auto& p : s.robot.vertices) {
    const Eigen::Vector3d w = q * p + offset;
    if (w.y() > max_y + offset.y() - 1e-9) tip_z = std::min(tip_z, w.z());
  }
  NarrowPassage elbow;
  elbow.description = "annulus between tube B and A's inner rim, the L's elbow at z = 0";
  elbow.pose = geometry::Pose(offset, q);
  elbow.clearance = clearance;
  // Toward B (+x) the inner face meets B's extreme vertex (-1, 0, 0); away
  // from it (-x) and along the annulus (-y) the elbow meets A's rim.
  elbow.blocked_shifts = {{2 * clearance, 0, 0}, {-2 * clearance, 0, 0}, {0, -4 * clearance, 0}};
  s.passages.push_back(elbow);
  NarrowPassage tip;
  tip.description = "annulus between tube B and A's inner rim, an arm tip at z = 0";
  tip.pose = geometry::Pose(offset - Eigen::Vector3d(0, 0, tip_z), q);
  tip.clearance = clearance;
  tip.blocked_shifts = {{-2 * clearance, 0, 0}, {0, 4 * clearance, 0}};
  s.passages.push_back(tip);
  return s;
}

}  // namespace

SceneGenerator torus_scene_generator() {
  SceneGenerator g;
  g.name = "torus";
  g.summary = "L-shaped plate up through two interlinked tori (paper Fig. 7)";
  g.parameters = {{"clearance", 0.01, 0.2, kPaperClearance, "scene units (torus minor radius 1)",
                   "gap between the plate and each torus in the passage"}};
  g.paper = {20, 5760, 2};
  g.build = build;
  return g;
}

}  // namespace rrrt::datasets

#include "datasets/alpha_scene.h"

#include "datasets/mesh_builders.h"

#include <cmath>

namespace rrrt::datasets {

namespace {

const double kPi = std::acos(-1.0);
constexpr double kTube = 0.5;        // tube radius
constexpr int kSides = 12;           // 12-gon cross-section
constexpr double kHalfAngle = 25.0;  // degrees between each strand and the x axis
constexpr double kTail = 1.8;        // strand length beyond the crossing
constexpr int kStrandSegments = 7;
constexpr int kArcSegments = 28;  // even: a ring sits exactly at the loop's top

struct Alpha {
  double loop_radius;                    // Rl
  double offset;                         // h: the strands' height above / below the crossing
  double to_tangent;                     // d: from X to where the loop meets each strand
  Eigen::Vector3d upper_dir, lower_dir;  // the strands' directions (away from the loop)
  Eigen::Vector3d loop_centre;
};

Alpha alpha_shape(double clearance) {
  Alpha a;
  const double beta = kHalfAngle * kPi / 180;
  const double step = (kPi + 2 * beta) / kArcSegments;
  // The sweep is a chain of prisms mitred at the rings. Each prism's inner
  // face toward the loop's axis is loop_radius cos(step / 2) - tube from it
  // (nearest at the segment's middle): the rod (radius tube) then clears it
  // by `clearance`. The top ring's mitre vertex rises tube / cos(step / 2)
  // above the centreline: the upper strand's bottom (a vertex straight down,
  // tube below it) then clears it by `clearance`.
  const double mitre = 1 / std::cos(step / 2);
  a.loop_radius = (2 * kTube + clearance) * mitre;
  a.offset = (a.loop_radius + kTube * mitre + kTube + clearance) / 2;
  a.to_tangent = a.loop_radius / std::tan(beta);
  a.upper_dir = Eigen::Vector3d(std::cos(beta), -std::sin(beta), 0);
  a.lower_dir = Eigen::Vector3d(std::cos(beta), std::sin(beta), 0);
  a.loop_centre = Eigen::Vector3d(-a.loop_radius / std::sin(beta), 0, 0);
  return a;
}

// Upper tail end -> crossing -> loop -> crossing -> lower tail end.
std::vector<Eigen::Vector3d> alpha_centreline(const Alpha& a) {
  const double beta = kHalfAngle * kPi / 180;
  const Eigen::Vector3d up(0, 0, a.offset);
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d upper_end = kTail * a.upper_dir + up, t1 = -a.to_tangent * a.upper_dir + up;
  for (int i = 0; i <= kStrandSegments; ++i) pts.push_back(upper_end + (t1 - upper_end) * i / kStrandSegments);
  const double a0 = kPi / 2 - beta, a1 = 3 * kPi / 2 + beta;  // counter-clockwise round the far side
  for (int i = 1; i <= kArcSegments; ++i) {
    const double t = static_cast<double>(i) / kArcSegments;
    const double ang = a0 + (a1 - a0) * t;
    pts.push_back(a.loop_centre + Eigen::Vector3d(a.loop_radius * std::cos(ang), a.loop_radius * std::sin(ang),
                                                  a.offset * std::cos(kPi * t)));
  }
  const Eigen::Vector3d t2 = -a.to_tangent * a.lower_dir - up, lower_end = kTail * a.lower_dir - up;
  for (int i = 1; i <= kStrandSegments; ++i) pts.push_back(t2 + (lower_end - t2) * i / kStrandSegments);
  return pts;
}

// The robot piece hangs in the vertical plane across the rod: its body +x
// (from its loop centre toward its crossing) points down, its body z (the
// direction of its strands' offset) along the rod.
Eigen::Quaterniond hanging_rotation(const Eigen::Vector3d& rod) {
  Eigen::Matrix3d axes;
  axes.col(0) = -Eigen::Vector3d::UnitZ();
  axes.col(2) = rod;
  axes.col(1) = axes.col(2).cross(axes.col(0));
  return Eigen::Quaterniond(axes);
}

// The robot piece hanging across the rod (the obstacle's lower strand).
struct HangingRobot {
  const Alpha& a;
  Eigen::Vector3d centre;  // the robot's body origin in the piece's frame
  Eigen::Vector3d rod = a.lower_dir;
  Eigen::Quaterniond hang = hanging_rotation(rod);
  Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(rod);  // horizontal, across the rod
  // Pose with the robot's loop centre on the rod's axis, `along` past X.
  geometry::Pose on_rod(double along) const {
    const Eigen::Vector3d axis_point = along * rod - Eigen::Vector3d(0, 0, a.offset);
    return geometry::Pose(axis_point - hang * (a.loop_centre - centre), hang);
  }
};

// Start, goal and witness. The goal is behind the obstacle's loop, on the
// rod's axis line, turned 90 degrees about the rod's direction: the straight
// motion from the start would drag the robot's loop into the obstacle's
// loop. The witness goes round instead: off the rod's end, sideways clear of
// the obstacle, back past it, and in to the goal.
void set_start_goal_and_witness(GeneratedScene& s, const geometry::TriangleMesh& piece, const HangingRobot& r) {
  // The robot reaches (offset + tube) along the rod either side of its loop
  // centre; the obstacle's loop starts `to_tangent` behind X.
  const double reach = r.a.offset + kTube;
  const double start_along = -r.a.to_tangent + reach + 0.3;
  const double free_along = kTail + reach + 0.6;  // wholly past the rod's end
  s.start = r.on_rod(start_along);
  const geometry::Pose released = r.on_rod(free_along);
  // The obstacle lies within `behind` along the rod's direction and within
  // `aside` of the rod sideways; the robot within `reach` along and
  // `half_width` sideways of its pose.
  double behind = 1e300, aside = 0, half_width = 0;
  for (const auto& p : piece.vertices) {
    behind = std::min(behind, p.dot(r.rod));
    aside = std::max(aside, std::abs(p.dot(r.side)));
  }
  for (const auto& p : s.robot.vertices) half_width = std::max(half_width, std::abs((r.hang * p).dot(r.side)));
  const double goal_along = behind - reach - 1.0;
  const Eigen::Vector3d clear_side = -(aside + half_width + 1.0) * r.side;
  const geometry::Pose far = r.on_rod(goal_along);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(kPi / 2, r.rod));
  const Eigen::Vector3d pivot = goal_along * r.rod - Eigen::Vector3d(0, 0, r.a.offset);
  s.goal = geometry::Pose(turn * (far.translation - pivot) + pivot, (turn * r.hang).normalized());
  s.witness = {s.start, released, geometry::Pose(released.translation + clear_side, r.hang),
               geometry::Pose(far.translation + clear_side, r.hang), s.goal};
}

// Bounds: the obstacle's box and every witness position, with a margin.
geometry::Bounds3 scene_bounds(const geometry::TriangleMesh& piece, const std::vector<geometry::Pose>& witness) {
  geometry::Bounds3 bounds = geometry::bounds_of(piece);
  for (const auto& w : witness) {
    bounds.min = bounds.min.cwiseMin(w.translation);
    bounds.max = bounds.max.cwiseMax(w.translation);
  }
  geometry::Bounds3 out;
  out.min = bounds.min - Eigen::Vector3d::Constant(2.0);
  out.max = bounds.max + Eigen::Vector3d::Constant(2.0);
  return out;
}

NarrowPassage crossing_passage(double clearance, const HangingRobot& r) {
  const double facet = kTube * (1 - std::cos(kPi / kSides));
  NarrowPassage crossing;
  crossing.description = "robot loop top under the upper strand at the crossing, loop round the rod";
  crossing.pose = r.on_rod(0.0);
  crossing.clearance = clearance;
  // Up into the upper strand, down or sideways into the rod; each shift
  // exceeds the largest possible gap (clearance + two facet depths) twice.
  const double shift = 2 * (clearance + 2 * facet);
  crossing.blocked_shifts = {shift * Eigen::Vector3d::UnitZ(), -shift * Eigen::Vector3d::UnitZ(), shift * r.side,
                             -shift * r.side};
  return crossing;
}

GeneratedScene build(const SceneParams& params) {
  const double clearance = params.at("clearance");
  const Alpha a = alpha_shape(clearance);
  GeneratedScene s;
  s.parameters = params;
  // The upper strand's first normal is +z, so its 12-gon has a vertex
  // straight down, toward the robot's loop top.
  const geometry::TriangleMesh piece =
      tube(alpha_centreline(a), kTube, kSides, Eigen::Vector3d::UnitZ(), "alpha_piece");
  geometry::TriangleMesh obstacle = piece;
  obstacle.name = "alpha_obstacle";
  s.obstacles.push_back(std::move(obstacle));

  const geometry::Bounds3 box = geometry::bounds_of(piece);
  const Eigen::Vector3d centre = (box.min + box.max) / 2;
  s.robot = piece;
  s.robot.name = "alpha_robot";
  for (auto& p : s.robot.vertices) p -= centre;

  const HangingRobot robot{a, centre};
  set_start_goal_and_witness(s, piece, robot);
  s.bounds = scene_bounds(piece, s.witness);
  s.passages.push_back(crossing_passage(clearance, robot));
  return s;
}

}  // namespace

SceneGenerator alpha_scene_generator() {
  SceneGenerator g;
  g.name = "alpha";
  g.summary = "separate two interlocked alpha-shaped tubes (paper Fig. 9)";
  g.parameters = {{"clearance", 0.01, 0.3, 0.05, "scene units (tube radius 0.5)",
                   "gap between the robot's loop and the rod, and under the crossing strand"}};
  g.paper = {1044, 1044, 1};
  g.build = build;
  return g;
}

}  // namespace rrrt::datasets

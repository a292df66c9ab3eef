#pragma once
// The straight motion between two poses (the local planner's path).
#include "geometry/disp.h"
#include "geometry/pose.h"

namespace rrrt::planning {

/// The pose at parameter s in [0, 1] of the straight motion from a to b:
/// translation of the body-frame origin linear in s, rotation by slerp along
/// the shortest arc (constant angular velocity about a fixed body-frame axis).
/// interpolate(a, b, 0) is a and interpolate(a, b, 1) is b, bit for bit; s
/// outside [0, 1] is clamped. Rotations must be unit quaternions.
geometry::Pose interpolate(const geometry::Pose& a, const geometry::Pose& b, double s);

/// A bound on how far any robot point travels along the motion from a to b,
/// per unit of s (scene units): |t_b - t_a| + theta * max_i |axis x p_i| over
/// the hull vertices p_i of `metric` (body frame), theta the relative rotation
/// angle and axis its unit body-frame axis. Proof: a point p moves with velocity
/// R(s) (theta axis x p) + (t_b - t_a), whose norm is at most the bound; the
/// maximum of the convex function |axis x p| over the robot is at a hull vertex.
/// So between parameters s0 < s1 no robot point moves farther than
/// (s1 - s0) * motion_length_bound (the certifier's windows rest on this).
double motion_length_bound(const geometry::DispMetric& metric, const geometry::Pose& a, const geometry::Pose& b);

/// The motion a -> b's speeds per unit of s, point by point: a robot point p
/// (body frame) moves at speed at most translation + angular * |axis x p|
/// (the proof above, before the maximum over the hull). Certification asks
/// each part of the robot for the clearance its own points need.
struct MotionRates {
  double translation = 0;                           ///< |t_b - t_a|, scene units
  double angular = 0;                               ///< theta, the relative rotation angle (radians)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< its unit body-frame axis
};
MotionRates motion_rates(const geometry::Pose& a, const geometry::Pose& b);

}  // namespace rrrt::planning

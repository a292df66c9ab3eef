#pragma once
// Rigid poses of the robot: translation plus unit quaternion.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rrrt::geometry {

/// A rigid transform x -> R x + t, R from a unit quaternion (Eigen's
/// (w, x, y, z) storage; the CLI and .path files use x y z qx qy qz qw).
struct Pose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

  Pose() = default;
  Pose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) : translation(t), rotation(q) {}

  static Pose identity() { return Pose(); }
  /// From position and axis-angle (OMPL.app's start.theta/start.axis); the axis
  /// need not be unit but must be non-zero (checked by the caller).
  static Pose from_axis_angle(const Eigen::Vector3d& t, const Eigen::Vector3d& axis, double theta);

  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return rotation * p + translation; }
  Pose inverse() const;
  /// (this * other)(x) = this(other(x)).
  Pose operator*(const Pose& other) const;
  Eigen::Matrix4d matrix() const;
  /// Rotation angle of the relative rotation between two poses, in [0, pi].
  static double rotation_angle_between(const Pose& a, const Pose& b);
};

}  // namespace rrrt::geometry

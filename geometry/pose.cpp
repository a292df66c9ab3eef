#include "geometry/pose.h"

#include <algorithm>
#include <cmath>

namespace rrrt::geometry {

Pose Pose::from_axis_angle(const Eigen::Vector3d& t, const Eigen::Vector3d& axis, double theta) {
  return Pose(t, Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis.normalized())));
}

Pose Pose::inverse() const {
  const Eigen::Quaterniond qi = rotation.conjugate();
  return Pose(-(qi * translation), qi);
}

Pose Pose::operator*(const Pose& other) const {
  return Pose(rotation * other.translation + translation, (rotation * other.rotation).normalized());
}

Eigen::Matrix4d Pose::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation.toRotationMatrix();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

double Pose::rotation_angle_between(const Pose& a, const Pose& b) {
  // |<qa, qb>| = cos(angle / 2); the absolute value folds q and -q together.
  const double c = std::min(1.0, std::abs(a.rotation.dot(b.rotation)));
  return 2.0 * std::acos(c);
}

}  // namespace rrrt::geometry

#include "planning/retraction/twist.h"

#include <Eigen/Geometry>

namespace rrrt::planning {

geometry::Pose apply_twist(const geometry::Pose& pose, const Twist& xi) {
  const Eigen::Vector3d v = xi.head<3>();
  const Eigen::Vector3d w = xi.tail<3>();
  const double angle = w.norm();
  Eigen::Quaterniond dq = Eigen::Quaterniond::Identity();
  if (angle > 0) dq = Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
  return geometry::Pose(pose.translation + v, (dq * pose.rotation).normalized());
}

Twist twist_between(const geometry::Pose& from, const geometry::Pose& to) {
  Eigen::Quaterniond dq = to.rotation * from.rotation.conjugate();
  if (dq.w() < 0) dq.coeffs() = -dq.coeffs();  // shortest rotation
  const Eigen::AngleAxisd aa(dq.normalized());
  Twist xi;
  xi.head<3>() = to.translation - from.translation;
  xi.tail<3>() = aa.axis() * aa.angle();
  return xi;
}

Eigen::Matrix<double, 3, 6> point_motion_jacobian(const Eigen::Vector3d& p, const Eigen::Vector3d& t) {
  const Eigen::Vector3d r = p - t;
  Eigen::Matrix<double, 3, 6> a;
  a.leftCols<3>().setIdentity();
  // w x r = -[r]x w
  a.rightCols<3>() << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
  return a;
}

Eigen::Matrix<double, 6, 6> object_norm_metric(const std::vector<Eigen::Vector3d>& world_points,
                                               const Eigen::Vector3d& origin) {
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  for (const auto& p : world_points) {
    const auto a = point_motion_jacobian(p, origin);
    m += a.transpose() * a;
  }
  if (!world_points.empty()) m /= static_cast<double>(world_points.size());
  const double scale = m.diagonal().maxCoeff();
  m.diagonal().array() += 1e-9 * (scale > 0 ? scale : 1.0);
  return m;
}

}  // namespace rrrt::planning

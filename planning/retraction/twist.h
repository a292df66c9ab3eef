#pragma once
// Small rigid motions as 6-D twists (the retraction's local coordinates).
#include "geometry/pose.h"

#include <Eigen/Core>

#include <vector>

namespace rrrt::planning {

/// A twist xi = (v, w): v the world-frame displacement of the robot's body
/// origin, w the world-frame rotation vector (axis * angle, radians). To first
/// order a robot point p (world frame) moves by v + w x (p - t), t the body
/// origin; this is the convention of geometry/contact_constraint.h.
using Twist = Eigen::Matrix<double, 6, 1>;

/// The pose reached by applying xi to `pose`: R' = exp(w) R, t' = t + v.
geometry::Pose apply_twist(const geometry::Pose& pose, const Twist& xi);

/// The twist taking `from` to `to` exactly under apply_twist (v = dt,
/// w = log(R_to R_from^T), shortest rotation).
Twist twist_between(const geometry::Pose& from, const geometry::Pose& to);

/// The 3x6 map A_p with A_p xi = v + w x (p - t): first-order motion of the
/// world point p under xi at a pose with body origin t.
Eigen::Matrix<double, 3, 6> point_motion_jacobian(const Eigen::Vector3d& p, const Eigen::Vector3d& t);

/// Object-norm metric M = sum_p A_p^T A_p / n over the given world points
/// (Tang and Kim's object norm; the mean squared point displacement of a
/// twist is xi^T M xi to first order). Positive definite unless the points
/// are collinear; a tiny ridge keeps it invertible then.
Eigen::Matrix<double, 6, 6> object_norm_metric(const std::vector<Eigen::Vector3d>& world_points,
                                               const Eigen::Vector3d& origin);

}  // namespace rrrt::planning

#pragma once
// The one place a Pose becomes the affine map applied to robot coordinates.
//
// Internal to geometry/cgal/. Every exact query (collision, distance,
// contacts) must pose robot vertices through RigidMap::apply, so that they
// all see bit-identical transformed coordinates: "touching" found by one
// query is "touching" for the others.
#include "geometry/input_error.h"
#include "geometry/pose.h"

#include <Eigen/Core>

#include <cmath>

namespace rrrt::geometry::cgal {

/// x -> m x + t in double, with a fixed evaluation order.
struct RigidMap {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  /// The map of `pose`. The quaternion is normalized first (a non-unit
  /// quaternion is accepted and means its normalized rotation). Throws
  /// InputError for a non-finite pose or a zero quaternion.
  static RigidMap from_pose(const Pose& pose) {
    const Eigen::Vector4d q = pose.rotation.coeffs();
    if (!q.allFinite() || !pose.translation.allFinite())
      throw InputError("robot pose has a non-finite coordinate (expected finite x y z qx qy qz qw)");
    const double norm = q.norm();
    if (!(norm > 0)) throw InputError("robot pose has a zero quaternion (expected a unit quaternion)");
    RigidMap map;
    map.m = Eigen::Quaterniond(q / norm).toRotationMatrix();
    map.t = pose.translation;
    return map;
  }

  /// m p + t, each coordinate as ((m0 p0 + m1 p1) + m2 p2) + t, the same order
  /// as CGAL's Aff_transformation_3, so a reference built from (m, t) poses
  /// points identically.
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const {
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) out[i] = ((m(i, 0) * p[0] + m(i, 1) * p[1]) + m(i, 2) * p[2]) + t[i];
    return out;
  }
};

}  // namespace rrrt::geometry::cgal

#include "geometry/contact_constraint.h"

#include "geometry/triangle_distance.h"

#include <Eigen/Geometry>

#include <cmath>

namespace rrrt::geometry {

TwistGradient contact_jacobian(const ContactPair& pair, const Pose& pose) {
  TwistGradient j;
  j.head<3>() = pair.normal.transpose();
  j.tail<3>() = (pair.robot_point - pose.translation).cross(pair.normal).transpose();
  return j;
}

double linearized_separation(const ContactPair& pair, const Pose& pose, const Twist& xi) {
  return pair.separation + contact_jacobian(pair, pose).dot(xi.transpose());
}

namespace {

Eigen::Vector3d robot_vertex(const Scene& scene, const Pose& pose, int i) {
  return pose.apply(scene.robot.vertices[static_cast<std::size_t>(i)]);
}

Eigen::Vector3d obstacle_vertex(const Scene& scene, const ContactPair& pair, int i) {
  return scene.obstacles[static_cast<std::size_t>(pair.triangles.obstacle)].vertices[static_cast<std::size_t>(i)];
}

double plane_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0 ? n.dot(x - a) / len : 0.0;
}

}  // namespace

double contact_separation(const ContactPair& pair, const Scene& scene, const Pose& pose) {
  const auto& r = pair.robot_feature;
  const auto& o = pair.obstacle_feature;
  const double side = pair.exact_side;
  switch (pair.kind) {
    case FeatureKind::VertexFace:
      return side * plane_distance(robot_vertex(scene, pose, r[0]), obstacle_vertex(scene, pair, o[0]),
                                   obstacle_vertex(scene, pair, o[1]), obstacle_vertex(scene, pair, o[2]));
    case FeatureKind::FaceVertex:
      return side * plane_distance(obstacle_vertex(scene, pair, o[0]), robot_vertex(scene, pose, r[0]),
                                   robot_vertex(scene, pose, r[1]), robot_vertex(scene, pose, r[2]));
    case FeatureKind::EdgeEdge: {
      const Eigen::Vector3d p0 = robot_vertex(scene, pose, r[0]), p1 = robot_vertex(scene, pose, r[1]);
      const Eigen::Vector3d q0 = obstacle_vertex(scene, pair, o[0]), q1 = obstacle_vertex(scene, pair, o[1]);
      const Eigen::Vector3d u = (p1 - p0).cross(q1 - q0);
      const double len = u.norm();
      return len > 0 ? side * u.dot(p0 - q0) / len : 0.0;
    }
    case FeatureKind::VertexEdge: {
      const Eigen::Vector3d v = robot_vertex(scene, pose, r[0]);
      const Eigen::Vector3d q0 = obstacle_vertex(scene, pair, o[0]), q1 = obstacle_vertex(scene, pair, o[1]);
      return (v - closest_point_on_segment(v, q0, q1)).norm();
    }
    case FeatureKind::EdgeVertex: {
      const Eigen::Vector3d x = obstacle_vertex(scene, pair, o[0]);
      const Eigen::Vector3d p0 = robot_vertex(scene, pose, r[0]), p1 = robot_vertex(scene, pose, r[1]);
      return (x - closest_point_on_segment(x, p0, p1)).norm();
    }
    case FeatureKind::VertexVertex:
      return (robot_vertex(scene, pose, r[0]) - obstacle_vertex(scene, pair, o[0])).norm();
  }
  return 0;
}

}  // namespace rrrt::geometry

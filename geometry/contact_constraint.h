#pragma once
// Contact pairs as linearizable constraints g(q) >= 0 in a 6-D twist: what
// the retraction step (paper Sec. III) builds its local contact space from.
//
// The twist convention, used everywhere in rrrt:
//   xi = (v, w), v = xi.head<3>() the world-frame translation of the robot's
//   reference point (the body origin, at pose.translation = t), w =
//   xi.tail<3>() the world-frame rotation vector (axis times angle, radians)
//   about that point. To first order a robot point p (world frame) moves by
//       dp = v + w x (p - t),
//   planning/retraction/twist.h (apply_twist, twist_between) maps a pose to the pose
//   this describes exactly: translation t + v, rotation exp(w) * R.
#include "geometry/collision_backend.h"
#include "geometry/pose.h"
#include "geometry/scene.h"

#include <Eigen/Core>

namespace rrrt::geometry {

/// A 6-D twist (v, w): see the file comment for the convention.
using Twist = Eigen::Matrix<double, 6, 1>;
/// The gradient of a scalar function of the pose with respect to a twist.
using TwistGradient = Eigen::Matrix<double, 1, 6>;

/// Gradient of the pair's separation g with respect to the twist at `pose`
/// (the pose the contact query ran at):
///     J = [ n^T, ((r - t) x n)^T ],
/// n the pair's unit normal (obstacle toward robot), r its robot witness
/// point, t = pose.translation. This holds for every feature kind: the
/// distance of two features changes, to first order, by n . dr where dr is
/// the motion of the robot's material point at r (for a robot face against an
/// obstacle vertex the face plane turns about the vertex's projection, which
/// is r). Units: 1 per scene unit of translation, scene units per radian.
TwistGradient contact_jacobian(const ContactPair& pair, const Pose& pose);

/// The linearized constraint value g + J xi (scene units): >= 0 predicts
/// that the features stay apart after the twist xi (valid for small xi; the
/// retraction treats it as g_i + J_i xi >= 0).
double linearized_separation(const ContactPair& pair, const Pose& pose, const Twist& xi);

/// The pair's constraint function g evaluated at another pose `pose` for the
/// same features (floating point; the scene gives the feature coordinates):
///   VF: face_side * n_f . (v - a), n_f the unit normal (b - a) x (c - a) of
///       the obstacle face, v the posed robot vertex;
///   FV: face_side * m . (o - a), m the posed robot face's unit normal;
///   EE: side * u . (p0 - q0) / |u|, u = (p1 - p0) x (q1 - q0) (the signed
///       distance of the two lines);
///   VE, EV: distance from the vertex to the edge's segment; VV: distance of
///       the two points (unsigned: never negative).
/// face_side / side is the pair's exact_side, so g > 0 on the side that was
/// free at the query pose and g < 0 once the features have passed through
/// each other (for VF/FV/EE). Degenerate inputs (a zero normal) give 0.
double contact_separation(const ContactPair& pair, const Scene& scene, const Pose& pose);

}  // namespace rrrt::geometry

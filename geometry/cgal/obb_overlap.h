#pragma once
// Conservative separation tests between oriented boxes and with segments.
//
// Internal to geometry/cgal/. "Conservative" means: a test may report
// "overlap" for boxes that are in fact apart (that only costs time), but it
// never reports "disjoint" for boxes whose real-number sets meet. Any axis
// that separates two convex sets proves them disjoint, whatever axis it is,
// so the only thing to guard is rounding in evaluating the projections:
// every comparison carries an absolute `margin` (scene units) that bounds
// that rounding (see rounding_margin()).
#include "geometry/cgal/obb_tree.h"

#include <Eigen/Core>

#include <cmath>

namespace rrrt::geometry::cgal {

/// Rounding margin for one query, from the largest magnitudes involved:
/// `obstacle_scale` (largest absolute obstacle coordinate), `robot_scale`
/// (largest absolute body-frame robot coordinate) and the pose translation.
///
/// Why it is enough: world-frame robot quantities are at most
/// S = obstacle_scale + sqrt(3) robot_scale + |t|_inf; each projection in the
/// tests below is a sum of at most a dozen products of rotation entries
/// (|r| <= 1 + 1e-15) with lengths <= 2 S, so with the rounding in posing the
/// box and in posing each vertex (m p + t, a few eps S) the total error is
/// below 1000 eps S ~ 2.2e-13 S. The margin is 1e-11 S: 45 times that,
/// still negligible against any box worth culling.
inline double rounding_margin(double obstacle_scale, double robot_scale, const Eigen::Vector3d& t) {
  const double s = obstacle_scale + 1.7320508075688772 * robot_scale + t.cwiseAbs().maxCoeff();
  return 1e-11 * s + 1e-300;
}

/// The image of a body-frame box under x -> m x + t (a world-frame box).
inline Obb pose_box(const Obb& body, const Eigen::Matrix3d& m, const Eigen::Vector3d& t) {
  Obb w;
  w.axes.noalias() = m * body.axes;
  w.center.noalias() = m * body.center;
  w.center += t;
  w.half = body.half;
  w.radius = body.radius;
  return w;
}

/// True when boxes `a` and `b` (same frame) are certainly disjoint: a ball
/// test, then the 15 separating axes of two boxes (3 + 3 face normals, 9
/// edge cross products), each with `margin` added to the overlap side.
inline bool obb_disjoint(const Obb& a, const Obb& b, double margin) {
  const Eigen::Vector3d d = b.center - a.center;
  const double reach = a.radius + b.radius + margin;
  if (d.squaredNorm() > reach * reach) return true;

  // b in a's frame: rotation r = a^T b (built a row at a time, so an early
  // exit on a's axes skips the rest), translation t = a^T d.
  const Eigen::Matrix3d& A = a.axes;
  const Eigen::Matrix3d& B = b.axes;
  const Eigen::Vector3d& ha = a.half;
  const Eigen::Vector3d& hb = b.half;
  double t[3], r[3][3], ar[3][3];
  for (int i = 0; i < 3; ++i) {
    t[i] = A.col(i).dot(d);
    for (int j = 0; j < 3; ++j) {
      r[i][j] = A.col(i).dot(B.col(j));
      ar[i][j] = std::abs(r[i][j]);
    }
    if (std::abs(t[i]) > ha[i] + hb[0] * ar[i][0] + hb[1] * ar[i][1] + hb[2] * ar[i][2] + margin) return true;
  }
  for (int j = 0; j < 3; ++j)
    if (std::abs(t[0] * r[0][j] + t[1] * r[1][j] + t[2] * r[2][j]) >
        ha[0] * ar[0][j] + ha[1] * ar[1][j] + ha[2] * ar[2][j] + hb[j] + margin)
      return true;

  // a_i x b_j: with (i, i1, i2) and (j, j1, j2) cyclic.
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double dist = std::abs(t[i2] * r[i1][j] - t[i1] * r[i2][j]);
      const double ra = ha[i1] * ar[i2][j] + ha[i2] * ar[i1][j];
      const double rb = hb[j1] * ar[i][j2] + hb[j2] * ar[i][j1];
      if (dist > ra + rb + margin) return true;
    }
  }
  return false;
}

/// True when the segment [p, q] is certainly disjoint from box `a`.
/// Axes: the box's three, and each box axis crossed with the segment; the
/// cross-axis projections scale with |q - p|, so their margin does too.
inline bool segment_obb_disjoint(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Obb& a, double margin) {
  const Eigen::Vector3d mid = 0.5 * (p + q);
  const Eigen::Vector3d hw = 0.5 * (q - p);
  const Eigen::Vector3d tt = a.axes.transpose() * (mid - a.center);
  const Eigen::Vector3d h = a.axes.transpose() * hw;
  const Eigen::Vector3d ah = h.cwiseAbs();
  for (int i = 0; i < 3; ++i)
    if (std::abs(tt[i]) > a.half[i] + ah[i] + margin) return true;
  const double cross_margin = margin * (ah.sum() + 1.0);
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    const double dist = std::abs(tt[i1] * h[i2] - tt[i2] * h[i1]);
    if (dist > a.half[i1] * ah[i2] + a.half[i2] * ah[i1] + cross_margin) return true;
  }
  return false;
}

/// True when point `p` is certainly outside box `a`.
inline bool point_outside_obb(const Eigen::Vector3d& p, const Obb& a, double margin) {
  const Eigen::Vector3d tt = a.axes.transpose() * (p - a.center);
  return (tt.cwiseAbs() - a.half).maxCoeff() > margin;
}

}  // namespace rrrt::geometry::cgal

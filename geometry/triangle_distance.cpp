#include "geometry/triangle_distance.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <utility>

namespace rrrt::geometry {

Eigen::Vector3d closest_point_on_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                         double* t_out) {
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  double t = 0;
  if (dd > 0) t = std::clamp((x - a).dot(d) / dd, 0.0, 1.0);
  if (t_out) *t_out = t;
  // Endpoints returned exactly, so vertex witnesses are the vertices themselves.
  if (t == 0) return a;
  if (t == 1) return b;
  return a + t * d;
}

namespace {

/// The orthogonal projection of x onto the triangle's plane when it lies in
/// the closed triangle, as the convex combination a + v ab + w ac (so the
/// result is on the triangle even for slivers, where the plane's normal is
/// ill-conditioned). False for zero-area triangles and outside projections.
bool face_projection(const Eigen::Vector3d& x, const TriangleCorners& t, Eigen::Vector3d& out) {
  const Eigen::Vector3d ab = t[1] - t[0], ac = t[2] - t[0], ax = x - t[0];
  const double d00 = ab.dot(ab), d01 = ab.dot(ac), d11 = ac.dot(ac);
  const double det = d00 * d11 - d01 * d01;
  if (!(det > 0)) return false;
  const double b0 = ab.dot(ax), b1 = ac.dot(ax);
  const double v = (d11 * b0 - d01 * b1) / det, w = (d00 * b1 - d01 * b0) / det;
  if (!(v >= 0 && w >= 0 && v + w <= 1)) return false;
  out = t[0] + v * ab + w * ac;
  return true;
}

}  // namespace

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& x, const TriangleCorners& t) {
  // Every candidate lies on the triangle, so the nearest of them is never
  // closer than the truth; the face candidate is the answer for a proper
  // triangle, the edges for outside points and for slivers.
  Eigen::Vector3d best = closest_point_on_segment(x, t[0], t[1]);
  double best_d = (best - x).squaredNorm();
  Eigen::Vector3d p;
  if (face_projection(x, t, p) && (p - x).squaredNorm() < best_d) {
    best = p;
    best_d = (p - x).squaredNorm();
  }
  for (const auto& [u, v] : {std::pair{&t[1], &t[2]}, std::pair{&t[2], &t[0]}}) {
    p = closest_point_on_segment(x, *u, *v);
    const double d = (p - x).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = p;
    }
  }
  return best;
}

ClosestPoints closest_points_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                      const Eigen::Vector3d& q1, double* s_out, double* t_out) {
  // Ericson, Real-Time Collision Detection, 5.1.9, with exact zero tests for
  // degenerate segments and a clamp-then-recompute for the parallel case.
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a == 0 && e == 0) {
    s = t = 0;
  } else if (a == 0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e == 0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; 0 when parallel
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  if (s_out) *s_out = s;
  if (t_out) *t_out = t;
  ClosestPoints out;
  out.p = s == 0 ? p0 : (s == 1 ? p1 : Eigen::Vector3d(p0 + s * d1));
  out.q = t == 0 ? q0 : (t == 1 ? q1 : Eigen::Vector3d(q0 + t * d2));
  out.squared_distance = (out.p - out.q).squaredNorm();
  return out;
}

ClosestPoints closest_points_disjoint_triangles(const TriangleCorners& a, const TriangleCorners& b) {
  ClosestPoints best;
  best.squared_distance = -1;
  auto consider = [&best](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    const double d = (p - q).squaredNorm();
    if (best.squared_distance < 0 || d < best.squared_distance) {
      best.squared_distance = d;
      best.p = p;
      best.q = q;
    }
  };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const ClosestPoints c =
          closest_points_segments(a[static_cast<std::size_t>(i)], a[static_cast<std::size_t>((i + 1) % 3)],
                                  b[static_cast<std::size_t>(j)], b[static_cast<std::size_t>((j + 1) % 3)]);
      consider(c.p, c.q);
    }
  // Vertex against face interior; vertex against the other's edges is
  // already among the segment pairs (an endpoint of one segment).
  Eigen::Vector3d p;
  for (const auto& v : a)
    if (face_projection(v, b, p)) consider(v, p);
  for (const auto& v : b)
    if (face_projection(v, a, p)) consider(p, v);
  return best;
}

}  // namespace rrrt::geometry

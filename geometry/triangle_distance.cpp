#include "geometry/triangle_distance.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <utility>

namespace rrrt::geometry {

Eigen::Vector3d closest_point_on_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b, double* t_out) {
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

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& x, const TriangleCorners& t) {
  const Eigen::Vector3d& a = t[0];
  const Eigen::Vector3d& b = t[1];
  const Eigen::Vector3d& c = t[2];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double nn = n.squaredNorm();
  if (nn > 0) {
    // Inside the prism over the triangle: the three edge tests agree in sign
    // with the normal (the projection lies in the closed triangle).
    const bool in_ab = (b - a).cross(x - a).dot(n) >= 0;
    const bool in_bc = (c - b).cross(x - b).dot(n) >= 0;
    const bool in_ca = (a - c).cross(x - c).dot(n) >= 0;
    if (in_ab && in_bc && in_ca) return x - ((x - a).dot(n) / nn) * n;
  }
  Eigen::Vector3d best = closest_point_on_segment(x, a, b);
  double best_d = (best - x).squaredNorm();
  for (const auto& [u, v] : {std::pair{&b, &c}, std::pair{&c, &a}}) {
    const Eigen::Vector3d p = closest_point_on_segment(x, *u, *v);
    const double d = (p - x).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = p;
    }
  }
  return best;
}

ClosestPoints closest_points_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                      const Eigen::Vector3d& q0, const Eigen::Vector3d& q1, double* s_out,
                                      double* t_out) {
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
      const ClosestPoints c = closest_points_segments(a[static_cast<std::size_t>(i)], a[static_cast<std::size_t>((i + 1) % 3)],
                                                      b[static_cast<std::size_t>(j)], b[static_cast<std::size_t>((j + 1) % 3)]);
      consider(c.p, c.q);
    }
  for (const auto& v : a) consider(v, closest_point_on_triangle(v, b));
  for (const auto& v : b) consider(closest_point_on_triangle(v, a), v);
  return best;
}

}  // namespace rrrt::geometry

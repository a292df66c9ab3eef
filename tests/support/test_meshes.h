#pragma once
// Small hand-built meshes and random soups for geometry tests.
#include "geometry/mesh.h"
#include "geometry/pose.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <string>

namespace rrrt::test {

using geometry::TriangleMesh;

/// Axis-aligned box [lo, hi], 8 vertices, 12 triangles, closed and
/// consistently oriented (outward normals; inward when `inward`).
inline TriangleMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool inward = false) {
  TriangleMesh m;
  m.name = "box";
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  // Outward-facing quads (counter-clockwise seen from outside), as two triangles each.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  if (inward)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

inline TriangleMesh unit_box() { return box_mesh(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)); }

/// One triangle.
inline TriangleMesh triangle_mesh(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  TriangleMesh m;
  m.name = "triangle";
  m.vertices = {a, b, c};
  m.triangles = {{0, 1, 2}};
  return m;
}

/// Closed torus around the z axis: major radius R, minor radius r.
inline TriangleMesh torus_mesh(double R, double r, int nu, int nv,
                               const Eigen::Vector3d& center = Eigen::Vector3d::Zero()) {
  TriangleMesh m;
  m.name = "torus";
  const double two_pi = 6.283185307179586;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = two_pi * i / nu, v = two_pi * j / nv;
      m.vertices.emplace_back(center + Eigen::Vector3d((R + r * std::cos(v)) * std::cos(u),
                                                       (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)));
    }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

/// A random soup of `n` triangles in [0, size]^3 with corners on a grid of
/// step size/8 (so touching and coplanar contacts are common), about one in
/// eight of them degenerate (a repeated corner, three collinear corners or
/// one point).
inline TriangleMesh random_soup(std::mt19937& rng, int n, double size) {
  std::uniform_int_distribution<int> cell(0, 8);
  std::uniform_int_distribution<int> kind(0, 15);
  auto grid_point = [&]() -> Eigen::Vector3d {
    const double x = cell(rng), y = cell(rng), z = cell(rng);  // in this order
    return Eigen::Vector3d(x, y, z) * (size / 8);
  };
  TriangleMesh m;
  m.name = "random soup";
  for (int f = 0; f < n; ++f) {
    Eigen::Vector3d a = grid_point(), b = grid_point(), c = grid_point();
    switch (kind(rng)) {
      case 0: b = a; break;                  // repeated corner: a segment
      case 1: c = a + 2.0 * (b - a); break;  // collinear, distinct
      case 2: b = c = a; break;              // a point
      default: break;
    }
    const int base = static_cast<int>(m.vertices.size());
    m.vertices.push_back(a);
    m.vertices.push_back(b);
    m.vertices.push_back(c);
    m.triangles.push_back({base, base + 1, base + 2});
  }
  return m;
}

/// A uniformly random rotation (Shoemake) and a translation in [lo, hi]^3.
inline geometry::Pose random_pose(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u01(0, 1), ut(lo, hi);
  const double u1 = u01(rng), u2 = u01(rng), u3 = u01(rng);
  const double two_pi = 6.283185307179586;
  Eigen::Quaterniond q(std::sqrt(u1) * std::cos(two_pi * u3), std::sqrt(1 - u1) * std::sin(two_pi * u2),
                       std::sqrt(1 - u1) * std::cos(two_pi * u2), std::sqrt(u1) * std::sin(two_pi * u3));
  return geometry::Pose(Eigen::Vector3d(ut(rng), ut(rng), ut(rng)), q.normalized());
}

/// A pose whose rotation is the identity or a half turn about a coordinate
/// axis (exact matrix entries 0, +-1) and whose translation is on a grid of
/// `step`: posing is then exact, so grid contacts stay exact contacts.
inline geometry::Pose grid_pose(std::mt19937& rng, int cells, double step) {
  std::uniform_int_distribution<int> c(-cells, cells), turn(0, 3);
  const Eigen::Quaterniond turns[4] = {Eigen::Quaterniond(1, 0, 0, 0), Eigen::Quaterniond(0, 1, 0, 0),
                                       Eigen::Quaterniond(0, 0, 1, 0), Eigen::Quaterniond(0, 0, 0, 1)};
  return geometry::Pose(Eigen::Vector3d(c(rng), c(rng), c(rng)) * step, turns[turn(rng)]);
}

}  // namespace rrrt::test

#pragma once
// Hand-built meshes for the render tests: the shared ones (tests/support),
// under the names the render tests use.
#include "support/test_meshes.h"

#include <cmath>
#include <memory>

namespace rrrt::render::test {

/// An axis-aligned box soup: outward orientation unless `flip_some` (then
/// every other triangle is reversed, as soups are).
inline geometry::TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool flip_some = false) {
  geometry::TriangleMesh m = rrrt::test::box_mesh(lo, hi);
  if (flip_some)
    for (std::size_t i = 0; i < m.triangles.size(); i += 2) std::swap(m.triangles[i][1], m.triangles[i][2]);
  return m;
}

inline std::shared_ptr<const geometry::TriangleMesh> shared_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return std::make_shared<const geometry::TriangleMesh>(box(lo, hi));
}

using rrrt::test::triangle_mesh;
inline geometry::TriangleMesh triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return triangle_mesh(a, b, c);
}

}  // namespace rrrt::render::test
namespace rrrt::render::test {

/// A flange-like plate: an annulus (radii r_in < r_out, thickness h, centred
/// on the origin, axis z) with `segments` steps around: 8 triangles each.
inline geometry::TriangleMesh annulus(double r_in, double r_out, double h, int segments) {
  geometry::TriangleMesh m;
  m.name = "annulus";
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / segments;
    for (double r : {r_in, r_out})
      for (double z : {-0.5 * h, 0.5 * h}) m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  auto v = [&](int i, int k) { return ((i % segments) * 4) + k; };  // k: 0 in-lo, 1 in-hi, 2 out-lo, 3 out-hi
  for (int i = 0; i < segments; ++i) {
    const int quads[4][4] = {{v(i, 0), v(i + 1, 0), v(i + 1, 1), v(i, 1)},
                             {v(i, 2), v(i, 3), v(i + 1, 3), v(i + 1, 2)},
                             {v(i, 1), v(i + 1, 1), v(i + 1, 3), v(i, 3)},
                             {v(i, 0), v(i, 2), v(i + 1, 2), v(i + 1, 0)}};
    for (const auto& q : quads) {
      m.triangles.push_back({q[0], q[1], q[2]});
      m.triangles.push_back({q[0], q[2], q[3]});
    }
  }
  return m;
}

/// A pipe elbow: a tube of radius `r` bent by `angle` radians on a circle of
/// radius `bend` in the xz plane, centred so its vertex mean is near the
/// origin; `around` x `along` quads, 2 triangles each (open ends).
inline geometry::TriangleMesh elbow(double r, double bend, double angle, int around, int along) {
  geometry::TriangleMesh m;
  m.name = "elbow";
  for (int j = 0; j <= along; ++j) {
    const double t = angle * j / along;
    const Eigen::Vector3d c(bend * std::cos(t) - bend, 0, bend * std::sin(t));
    const Eigen::Vector3d radial(std::cos(t), 0, std::sin(t));
    for (int i = 0; i < around; ++i) {
      const double a = 2 * 3.14159265358979323846 * i / around;
      m.vertices.push_back(c + r * (std::cos(a) * radial + std::sin(a) * Eigen::Vector3d::UnitY()));
    }
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : m.vertices) mean += p;
  mean /= static_cast<double>(m.vertices.size());
  for (auto& p : m.vertices) p -= mean;
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      const int a = j * around + i, b = j * around + (i + 1) % around, c = a + around, d = b + around;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  return m;
}

}  // namespace rrrt::render::test

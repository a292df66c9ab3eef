#pragma once
// Hand-built meshes for the render tests (no dependency on mesh readers).
#include "geometry/mesh.h"

#include <memory>

namespace rrrt::render::test {

/// An axis-aligned box soup: 8 corners, 12 triangles, outward orientation
/// unless `flip_some` (then every other triangle is reversed, as soups are).
inline geometry::TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool flip_some = false) {
  geometry::TriangleMesh m;
  m.name = "box";
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  if (flip_some)
    for (std::size_t i = 0; i < m.triangles.size(); i += 2) std::swap(m.triangles[i][1], m.triangles[i][2]);
  return m;
}

inline std::shared_ptr<const geometry::TriangleMesh> shared_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return std::make_shared<const geometry::TriangleMesh>(box(lo, hi));
}

/// One triangle.
inline geometry::TriangleMesh triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  geometry::TriangleMesh m;
  m.name = "triangle";
  m.vertices = {a, b, c};
  m.triangles = {{0, 1, 2}};
  return m;
}

}  // namespace rrrt::render::test

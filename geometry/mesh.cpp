#include "geometry/mesh.h"

#include <limits>

namespace rrrt::geometry {

Bounds3 bounds_of(const TriangleMesh& mesh) {
  Bounds3 b;
  const double inf = std::numeric_limits<double>::infinity();
  b.min.setConstant(inf);
  b.max.setConstant(-inf);
  auto grow = [&b](const Eigen::Vector3d& p) {
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  };
  if (mesh.triangles.empty()) {
    for (const auto& p : mesh.vertices) grow(p);
  } else {
    for (const auto& t : mesh.triangles)
      for (int k : t) grow(mesh.vertices[static_cast<std::size_t>(k)]);
  }
  if (b.min.x() > b.max.x()) b = Bounds3{};  // no points: a zero box at the origin
  return b;
}

void append_mesh(TriangleMesh& into, const TriangleMesh& other) {
  const int offset = static_cast<int>(into.vertices.size());
  into.vertices.insert(into.vertices.end(), other.vertices.begin(), other.vertices.end());
  into.triangles.reserve(into.triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) into.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

}  // namespace rrrt::geometry

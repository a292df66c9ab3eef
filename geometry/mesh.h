#pragma once
// A triangle soup: the only mesh type rrrt uses.
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace rrrt::geometry {

/// A triangle soup: a point array and index triples into it.
///
/// Nothing assumes the soup is closed, manifold, consistently oriented or free
/// of degenerate (zero-area, repeated-vertex) or duplicate triangles: the soup
/// is kept exactly as the file has it. Coordinates are doubles in the mesh's
/// own frame (the body frame for a robot, the world frame for obstacles).
struct TriangleMesh {
  using Triangle = std::array<int, 3>;

  std::vector<Eigen::Vector3d> vertices;  ///< #V points
  std::vector<Triangle> triangles;        ///< #F index triples into vertices
  std::string name;                       ///< where it came from (file path or generator)

  bool empty() const { return triangles.empty(); }
  std::size_t num_triangles() const { return triangles.size(); }
  const Eigen::Vector3d& corner(std::size_t face, int k) const {
    return vertices[static_cast<std::size_t>(triangles[face][static_cast<std::size_t>(k)])];
  }
};

/// Axis-aligned bounds of a point set.
struct Bounds3 {
  Eigen::Vector3d min{0, 0, 0};
  Eigen::Vector3d max{0, 0, 0};
  Eigen::Vector3d extent() const { return max - min; }
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

/// Bounds of the vertices referenced by triangles (all vertices if none).
Bounds3 bounds_of(const TriangleMesh& mesh);

/// Appends `other` to `into`, offsetting indices (a soup union; nothing merged).
void append_mesh(TriangleMesh& into, const TriangleMesh& other);

}  // namespace rrrt::geometry

#include "geometry/mesh_stats.h"

#include <gtest/gtest.h>

using rrrt::geometry::mesh_stats;
using rrrt::geometry::MeshStats;
using rrrt::geometry::TriangleMesh;

namespace {

// Unit cube, 12 outward triangles, consistently oriented.
TriangleMesh cube() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return m;
}

TriangleMesh triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  TriangleMesh m;
  m.vertices = {a, b, c};
  m.triangles = {{0, 1, 2}};
  return m;
}

}  // namespace

TEST(MeshStats, ClosedBox) {
  const MeshStats s = mesh_stats(cube());
  EXPECT_EQ(s.vertices, 8u);
  EXPECT_EQ(s.distinct_points, 8u);
  EXPECT_EQ(s.triangles, 12u);
  EXPECT_EQ(s.bounds.min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(s.bounds.max, Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(s.edges, 18u);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.non_manifold_edges, 0u);
  EXPECT_EQ(s.inconsistent_edges, 0u);
  EXPECT_TRUE(s.closed);
  EXPECT_TRUE(s.closed_without_duplicates);
  EXPECT_TRUE(s.consistently_oriented);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.degenerate(), 0u);
  EXPECT_EQ(s.duplicate_triangles, 0u);
}

TEST(MeshStats, ClosedBoxWithEveryTriangleOnItsOwnVertices) {
  // As STL-like or COLLADA per-normal soups repeat points: topology is by coordinates.
  const TriangleMesh c = cube();
  TriangleMesh m;
  for (const auto& t : c.triangles) {
    const int base = static_cast<int>(m.vertices.size());
    for (int k : t) m.vertices.push_back(c.vertices[static_cast<std::size_t>(k)]);
    m.triangles.push_back({base, base + 1, base + 2});
  }
  const MeshStats s = mesh_stats(m);
  EXPECT_EQ(s.vertices, 36u);
  EXPECT_EQ(s.distinct_points, 8u);
  EXPECT_TRUE(s.closed);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.degenerate(), 0u);
}

TEST(MeshStats, OpenBox) {
  TriangleMesh m = cube();
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);  // drop the top
  const MeshStats s = mesh_stats(m);
  EXPECT_EQ(s.boundary_edges, 4u);
  EXPECT_EQ(s.edges, 17u);  // the top's diagonal is gone
  EXPECT_FALSE(s.closed);
  EXPECT_TRUE(s.consistently_oriented);
  EXPECT_EQ(s.unreferenced_vertices, 0u);
}

TEST(MeshStats, NonManifoldFan) {
  // Three triangles around the edge (0,0,0)-(1,0,0).
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, -1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshStats s = mesh_stats(m);
  EXPECT_EQ(s.edges, 7u);
  EXPECT_EQ(s.non_manifold_edges, 1u);
  EXPECT_EQ(s.boundary_edges, 6u);
  EXPECT_FALSE(s.closed);
  EXPECT_EQ(s.components, 1u);
}

TEST(MeshStats, DuplicatedAndFlippedFaces) {
  TriangleMesh m = cube();
  m.triangles.push_back({0, 1, 2});  // flipped copy of triangle 0 (0, 2, 1)
  m.triangles.push_back({5, 6, 4});  // same orientation as triangle 2 (rotated)
  m.triangles.push_back({6, 5, 4});  // flipped copy of triangle 2
  const MeshStats s = mesh_stats(m);
  EXPECT_EQ(s.duplicate_triangles, 3u);
  EXPECT_EQ(s.flipped_duplicates, 2u);
  EXPECT_EQ(s.duplicate_examples, (std::vector<int>{12, 13, 14}));
  EXPECT_FALSE(s.closed);
  EXPECT_GT(s.non_manifold_edges, 0u);
  EXPECT_TRUE(s.closed_without_duplicates);
}

TEST(MeshStats, DoubleSidedBoxIsClosedOnlyWithoutItsDuplicates) {
  TriangleMesh m = cube();
  for (std::size_t f = 0; f < 12; ++f) {
    const auto t = m.triangles[f];
    m.triangles.push_back({t[0], t[2], t[1]});
  }
  const MeshStats s = mesh_stats(m);
  EXPECT_EQ(s.duplicate_triangles, 12u);
  EXPECT_EQ(s.flipped_duplicates, 12u);
  EXPECT_EQ(s.non_manifold_edges, 18u);
  EXPECT_FALSE(s.closed);
  EXPECT_TRUE(s.closed_without_duplicates);
}

TEST(MeshStats, InconsistentOrientation) {
  TriangleMesh m = cube();
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  const MeshStats s = mesh_stats(m);
  EXPECT_TRUE(s.closed);
  EXPECT_FALSE(s.consistently_oriented);
  EXPECT_EQ(s.inconsistent_edges, 3u);
}

TEST(MeshStats, DegenerateTrianglesByKind) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 2, 3}, {2, 4, 6}};
  m.triangles = {
      {0, 1, 2},  // fine
      {0, 0, 1},  // repeated index
      {0, 3, 1},  // repeated point: 0 and 3 are both the origin
      {0, 4, 5},  // collinear: (0,0,0), (1,2,3), (2,4,6)
      {3, 3, 3},  // repeated index, no edges at all
  };
  const MeshStats s = mesh_stats(m);
  EXPECT_EQ(s.repeated_index, 2u);
  EXPECT_EQ(s.repeated_point, 1u);
  EXPECT_EQ(s.collinear, 1u);
  EXPECT_EQ(s.degenerate(), 4u);
  EXPECT_EQ(s.degenerate_examples, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(s.distinct_points, 5u);
  // The point triangle is a component of its own; (0,0,1) and (0,3,1) share
  // the edge {origin, (1,0,0)} with triangle 0, and the collinear one shares
  // nothing.
  EXPECT_EQ(s.components, 3u);
}

TEST(MeshStats, CollinearityIsExactNotRounded) {
  // In doubles, (0.3, 0.2) x (0.3*7, 0.2*7) rounds to exactly 0, yet the
  // three points are not collinear: the exact predicate must say so.
  const Eigen::Vector3d q(0.3, 0.2, 0), r(0.3 * 7.0, 0.2 * 7.0, 0);
  ASSERT_EQ(q.x() * r.y() - q.y() * r.x(), 0.0);
  EXPECT_EQ(mesh_stats(triangle({0, 0, 0}, q, r)).collinear, 0u);
  // A sliver 1e-300 off the line is not collinear either; a true line is.
  EXPECT_EQ(mesh_stats(triangle({0, 0, 0}, {1, 1, 1}, {2, 2, 2 + 4e-16})).collinear, 0u);
  EXPECT_EQ(mesh_stats(triangle({0, 0, 0}, {1, 1, 1}, {1e-300, 1e-300, 0})).collinear, 0u);
  EXPECT_EQ(mesh_stats(triangle({1e6, 1e6, 1e6}, {1e6 + 1, 1e6 + 1, 1e6 + 1}, {1e6 + 3, 1e6 + 3, 1e6 + 3})).collinear,
            1u);
}

TEST(MeshStats, TwoComponentsAndUnreferencedVertices) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {9, 9, 9}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  const MeshStats s = mesh_stats(m);
  EXPECT_EQ(s.components, 2u);
  EXPECT_EQ(s.unreferenced_vertices, 1u);
  EXPECT_EQ(s.bounds.max, Eigen::Vector3d(6, 1, 0));  // the unused vertex is not in the bounds
  // Touching at a single point does not connect: components are edge-connected.
  m.vertices[3] = {1, 0, 0};
  EXPECT_EQ(mesh_stats(m).components, 2u);
}

#pragma once
// Reference collision answers for tests and benchmarks (CGAL-free header).
//
// Two independent references for the exact backend: brute force over all
// triangle pairs (same posing, same exact predicates, no trees), and CGAL's
// stock Rigid_triangle_mesh_collision_detection (its own trees, traversal
// and inclusion test). Neither is a fast path.
#include "geometry/collision_backend.h"
#include "geometry/pose.h"
#include "geometry/scene.h"

#include <memory>
#include <vector>

namespace rrrt::geometry::cgal {

/// Every (robot triangle, obstacle triangle) pair whose point sets
/// intersect at `pose`, by exact predicates on every pair (O(n m)): robot
/// vertices posed by the same RigidMap as CgalBackend, degenerate triangles
/// classified the same way. Surfaces only (no containment). Pairs are in
/// (obstacle, obstacle triangle, robot triangle) order.
std::vector<TrianglePair> brute_force_pairs(const Scene& scene, const Pose& pose);

/// CGAL 5.5's Rigid_triangle_mesh_collision_detection over the scene: the
/// robot as mesh 0 (transformation set per query from the same RigidMap
/// matrix), each non-empty obstacle as its own mesh. collides() is true when
/// the robot's surface meets an obstacle's or, for closed meshes, one
/// contains the other (CGAL's inclusion test: a whole mesh must be closed).
/// Each mesh must convert to a CGAL Surface_mesh (manifold, no repeated
/// vertices in a face): otherwise the constructor throws InputError.
/// Not thread safe (the transformation is state).
class StockCgalCollision {
 public:
  explicit StockCgalCollision(const Scene& scene);
  ~StockCgalCollision();
  bool collides(const Pose& pose);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rrrt::geometry::cgal

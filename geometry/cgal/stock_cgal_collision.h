#pragma once
// CGAL's stock rigid-mesh collision detection over a scene: an independent
// reference (its own trees, traversal and inclusion test) for the exact
// backend in tests and benchmarks, and a speed baseline. CGAL-free header.
#include "geometry/collision_backend.h"
#include "geometry/pose.h"
#include "geometry/scene.h"

#include <memory>

namespace rrrt::geometry::cgal {

/// CGAL 5.5's Rigid_triangle_mesh_collision_detection over the scene: the
/// robot as mesh 0 (transformation set per query from the same RigidMap
/// matrix), each non-empty obstacle as its own mesh. collides() is true when
/// the robot's surface meets an obstacle's or, for closed meshes, one
/// contains the other (CGAL's inclusion test: a whole mesh must be closed).
/// Each mesh must convert to a CGAL Surface_mesh (manifold, no repeated
/// vertices in a face): otherwise the constructor throws InputError, or,
/// with `repair`, passes the mesh through CGAL's repair_polygon_soup and
/// orient_polygon_soup first (which drop degenerate and duplicate faces:
/// then only a speed baseline, not a reference for that mesh).
/// Not thread safe (the transformation is state).
class StockCgalCollision {
 public:
  explicit StockCgalCollision(const Scene& scene, bool repair = false);
  ~StockCgalCollision();
  bool collides(const Pose& pose);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rrrt::geometry::cgal

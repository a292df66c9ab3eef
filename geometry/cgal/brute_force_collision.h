#pragma once
// Brute-force collision pairs: the exact backend's posing and predicates
// over every triangle pair, without trees. A reference for tests and
// benchmarks, not a fast path. CGAL-free header.
#include "geometry/collision_backend.h"
#include "geometry/pose.h"
#include "geometry/scene.h"

#include <vector>

namespace rrrt::geometry::cgal {

/// Every (robot triangle, obstacle triangle) pair whose point sets
/// intersect at `pose`, by exact predicates on every pair (O(n m)): robot
/// vertices posed by the same RigidMap as CgalBackend, degenerate triangles
/// classified the same way. Surfaces only (no containment). Pairs are in
/// (obstacle, obstacle triangle, robot triangle) order.
std::vector<TrianglePair> brute_force_pairs(const Scene& scene, const Pose& pose);

}  // namespace rrrt::geometry::cgal

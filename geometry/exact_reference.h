#pragma once
// The brute-force exact reference for collision and distance: the ground
// truth that the backends are tested and validated against.
#include "geometry/collision_backend.h"
#include "geometry/mesh.h"
#include "geometry/pose.h"
#include "geometry/scene.h"

#include <Eigen/Core>

#include <vector>

namespace rrrt::geometry {

/// The exact answer for one robot pose, from all triangle pairs.
struct ExactReference {
  /// Robot and obstacles touch or intersect (obstacles are closed sets), or
  /// one lies inside the other's closed surface (see exact_reference()).
  bool in_collision = false;
  bool by_containment = false;  ///< collision only through containment (surfaces disjoint)
  /// Squared minimum distance between the robot's surface and the obstacles'
  /// surfaces, in scene units squared: the exact rational rounded to a double
  /// (within one ulp). 0 exactly when in_collision (also for containment).
  /// +inf when there is no obstacle triangle. May underflow to 0 for gaps
  /// below about 1e-160 while in_collision is false: in_collision decides.
  double squared_distance = 0;
  /// A pair realizing the minimum distance, or an intersecting pair; kNone
  /// fields for containment without surface contact and for empty scenes.
  TrianglePair pair;
};

/// Exact collision and distance between the robot at `pose` and every
/// obstacle, by brute force over all triangle pairs (the reference, not a
/// fast path: O(#robot triangles x #obstacle triangles) exact tests).
///
/// Inputs: `scene` (robot in its body frame, obstacles in the world frame),
/// `pose` (body to world). The pose is applied in double vertex by vertex
/// exactly as the exact backend does (its RigidMap: rotation matrix of the
/// normalized quaternion, fixed evaluation order), so both see the same
/// doubles; from there on everything is exact rational arithmetic (CGAL
/// Epeck) on those posed coordinates.
///
/// Degenerate triangles are classified exactly: three equal corners are a
/// point, three collinear corners the segment between the two farthest, and
/// each is tested as what it is (never dropped, never NaN).
///
/// Containment (when `containment` is true), by the exact backend's rule:
/// which components of a soup are closed, and which triangle copies count
/// with which winding weight, is cgal::analyze_soup's definition (closed,
/// orientable shells; duplicated double-sided faces deduplicated; see
/// geometry/cgal/soup_topology.h) — a definition, shared. The geometry is
/// independent: when the surfaces are disjoint, the robot collides by
/// containment if a robot vertex has a nonzero winding number with respect
/// to an obstacle's closed components, or an obstacle vertex with respect to
/// the robot's, counted along an exact ray (Epeck, re-chosen whenever it
/// meets an edge, a vertex or a face's plane). Open or non-orientable soups
/// bound nothing.
ExactReference exact_reference(const Scene& scene, const Pose& pose, bool containment = true);

/// Exact squared distance between two triangles given by their corners
/// (world frame, any degeneracy allowed), rounded to a double; 0 exactly
/// when they intersect or touch. For tests of the backends' leaf distance.
double exact_triangle_squared_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                                       const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

/// Whether every triangle of `mesh` is in a closed component in the sense
/// of exact_reference() (cgal::analyze_soup; at least one triangle).
bool exact_mesh_is_closed(const TriangleMesh& mesh);

}  // namespace rrrt::geometry

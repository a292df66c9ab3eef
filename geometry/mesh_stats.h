#pragma once
// Statistics of a triangle soup: size, bounds, degeneracies, topology.
#include "geometry/mesh.h"

#include <cstddef>
#include <vector>

namespace rrrt::geometry {

/// What `rrrt mesh-info` reports about a soup.
///
/// Points versus vertices: the topology below identifies vertices by exact
/// coordinate equality, not by index, so a soup that repeats a point under
/// several indices (COLLADA's per-normal vertices, STL) is analysed as the
/// surface it describes. Nothing is changed in the mesh; no tolerance is
/// used anywhere (two points are the same point only if all three doubles
/// are equal; 0.0 and -0.0 are equal).
///
/// Edges: the edges of a triangle are the distinct unordered pairs of
/// distinct points among its corners, so a triangle (a, b, a) has the one
/// edge {a, b} and a triangle (a, a, a) has none.
struct MeshStats {
  std::size_t vertices = 0;               ///< entries of the vertex list
  std::size_t distinct_points = 0;        ///< distinct coordinates among them
  std::size_t unreferenced_vertices = 0;  ///< vertices no triangle uses
  std::size_t triangles = 0;
  Bounds3 bounds;  ///< of the referenced vertices (bounds_of)

  /// Zero-area triangles, each counted once, in the first class it fits:
  std::size_t repeated_index = 0;  ///< two corners have the same vertex index
  std::size_t repeated_point = 0;  ///< distinct indices, but two corners at the same coordinates
  std::size_t collinear = 0;       ///< three distinct points on a line (exact predicate)
  std::size_t degenerate() const { return repeated_index + repeated_point + collinear; }

  /// Triangles with the same three points as an earlier triangle (same
  /// multiset of points), in either orientation; flipped_duplicates of them
  /// have the opposite orientation to the first occurrence.
  std::size_t duplicate_triangles = 0;
  std::size_t flipped_duplicates = 0;

  std::size_t edges = 0;               ///< distinct edges
  std::size_t boundary_edges = 0;      ///< used by exactly one triangle
  std::size_t non_manifold_edges = 0;  ///< used by more than two triangles
  /// Edges used by exactly two triangles that traverse it in the same
  /// direction (only triangles with three distinct points have a direction).
  std::size_t inconsistent_edges = 0;

  /// Every edge is used by exactly two triangles (no boundary, no
  /// non-manifold edge) and there is at least one edge: the whole soup is a
  /// closed surface. (The exact backend decides containment per
  /// vertex-connected component and also requires consistent orientation:
  /// see geometry/cgal/soup_topology.h. A soup closed here and consistently
  /// oriented has every component closed in that sense.)
  bool closed = false;
  /// `closed` for the soup without its duplicate triangles (every triangle
  /// whose points repeat an earlier triangle's removed). Exporters such as
  /// SketchUp write double-sided faces, each triangle twice with opposite
  /// orientations: such a soup is not closed (every edge is used 4 times) but
  /// may be closed once one side is dropped, as OMPL.app's cubicles, Easy and
  /// bugtrap robots are.
  bool closed_without_duplicates = false;
  /// No inconsistent edge (meaningful for closed meshes: outward or inward
  /// throughout each component).
  bool consistently_oriented = false;

  /// Edge-connected components of triangles (a triangle without edges is a
  /// component of its own).
  std::size_t components = 0;

  /// The first (lowest-id) triangles of each kind, at most kExamples each,
  /// so that a report can point at them.
  static constexpr std::size_t kExamples = 8;
  std::vector<int> degenerate_examples;
  std::vector<int> duplicate_examples;
};

/// Computes MeshStats for `mesh` (indices must be in range and coordinates
/// finite, as read_mesh guarantees). O(n log n) in vertices plus triangles;
/// the collinearity test is CGAL's exact predicate on the doubles.
MeshStats mesh_stats(const TriangleMesh& mesh);

}  // namespace rrrt::geometry

#pragma once
// Connected components of a triangle soup, which of them are closed, and how
// to count a winding number over them.
//
// Internal to geometry/cgal/ (Eigen only): the exact backend tests
// containment only against closed components. Vertices are identified by
// their exact coordinates (soups from COLLADA often repeat a vertex per
// face), never merged in the mesh itself.
#include "geometry/mesh.h"

#include <cstdint>
#include <vector>

namespace rrrt::geometry::cgal {

/// Components, closedness and winding weights of a soup.
///
/// Components: two triangles are in the same component when they share a
/// point (a corner with equal coordinates), so each component is a
/// connected point set.
///
/// Faces: triangles with three distinct corners, grouped by their point set:
/// a group is one face of the surface. Duplicates are common (exporters
/// write double-sided faces: each triangle twice, opposite orientations, as
/// in all of OMPL.app's meshes). A face whose copies all have one
/// orientation has that orientation; one with copies of both is
/// double-sided and takes whatever orientation its neighbours need.
/// Triangles with a repeated corner (segments, points) are not faces: they
/// lie on the surface or dangle from it, and count for collision only.
///
/// Closed: every edge of the component's faces is shared by exactly two
/// faces, and the faces can be oriented consistently (each edge traversed
/// once each way) respecting the orientation of single-sided faces. The
/// same as mesh_stats' closed_without_duplicates, per component, plus
/// orientability. An edge-connected shell made only of double-sided faces
/// is oriented so that its signed volume is positive (outward).
///
/// Winding weights: per triangle, +1 or -1 for the one copy of each face of
/// a closed component that the winding count uses (-1 when that copy is
/// stored against the chosen orientation), 0 for every other triangle. The
/// winding number of a point is the sum, over proper ray crossings of
/// weighted triangles, of weight times crossing sign.
struct SoupTopology {
  std::vector<std::int32_t> component;       ///< per triangle: its component
  std::vector<std::int32_t> representative;  ///< per component: a vertex index of one of its triangles
  std::vector<std::uint8_t> closed;          ///< per component: 1 when closed (see above)
  std::vector<std::int8_t> winding_weight;   ///< per triangle (see above)
  std::size_t num_components() const { return representative.size(); }
  bool any_closed() const;
};

/// Analyzes `mesh` (indices must be in range).
SoupTopology analyze_soup(const TriangleMesh& mesh);

}  // namespace rrrt::geometry::cgal

#pragma once
// Connected components of a triangle soup and which of them are closed.
//
// Internal to geometry/cgal/ (Eigen only): the exact backend tests
// containment only against closed components. Vertices are identified by
// their exact coordinates (soups from COLLADA often repeat a vertex per
// face), never merged in the mesh itself.
#include "geometry/mesh.h"

#include <cstdint>
#include <vector>

namespace rrrt::geometry::cgal {

/// Components and closedness of a soup.
///
/// Two triangles are in the same component when they share a point (a
/// corner with equal coordinates): each component is a connected point set.
/// A component is closed when, over its triangles with three distinct
/// corners, every undirected edge {u, v} is used exactly once as u->v and
/// once as v->u (a closed, consistently oriented surface; it may touch
/// itself at vertices). Triangles with a repeated corner are segments or
/// points lying on that surface or dangling from it: they are ignored for
/// closedness, never for collision.
struct SoupTopology {
  std::vector<std::int32_t> component;        ///< per triangle: its component
  std::vector<std::int32_t> representative;   ///< per component: a vertex index of one of its triangles
  std::vector<std::uint8_t> closed;           ///< per component: 1 when closed (see above)
  std::size_t num_components() const { return representative.size(); }
  bool any_closed() const;
};

/// Analyzes `mesh` (indices must be in range).
SoupTopology analyze_soup(const TriangleMesh& mesh);

}  // namespace rrrt::geometry::cgal

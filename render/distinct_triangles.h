#pragma once
// Which triangles of a soup to draw: duplicates (the same three corners, in
// any order) only once.
#include "geometry/mesh.h"

#include <cstddef>
#include <vector>

namespace rrrt::render {

/// Corners identified by exact coordinates: weld[i] is the index of the
/// first vertex with vertex i's coordinates (+0.0 and -0.0 equal).
std::vector<int> weld_vertices(const geometry::TriangleMesh& mesh);

/// Indices of the triangles of `mesh` to draw, in order: every triangle
/// whose indices are in range, except repeats of an earlier triangle with
/// the same three corners (by weld_vertices, in any order or orientation).
///
/// Why: soups often hold each face twice with opposite orientations (the
/// OMPL.app environments do, to be "double-sided"). Drawn twice, a
/// translucent face would be twice as opaque, and every edge would look
/// non-manifold (four faces) to feature_edges. Geometry is unchanged: this
/// only decides what is drawn.
std::vector<std::size_t> distinct_triangles(const geometry::TriangleMesh& mesh, const std::vector<int>& weld);

}  // namespace rrrt::render

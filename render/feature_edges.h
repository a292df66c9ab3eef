#pragma once
// Feature edges of a triangle soup, for outlined figures.
#include "geometry/mesh.h"

#include <Eigen/Core>

#include <vector>

namespace rrrt::render {

/// The edges of `mesh` worth drawing as lines: boundary edges (one face),
/// non-manifold edges (three or more faces) and creases (two faces whose
/// normals differ by more than `crease_angle_deg`).
///
/// Works on soups: vertices are identified by exact coordinates (so a soup
/// with duplicated corner points still has shared edges), repeated faces
/// count once (distinct_triangles), and the second
/// face's normal is flipped when its orientation across the edge disagrees
/// with the first's, so inconsistently oriented soups get no false creases.
/// Zero-area faces (normal shorter than 1e-12 times the squared longest
/// edge) are left out. Output: endpoint pairs a0 b0 a1 b1 ... in the mesh's
/// frame, in a deterministic order.
std::vector<Eigen::Vector3d> feature_edges(const geometry::TriangleMesh& mesh, double crease_angle_deg);

}  // namespace rrrt::render

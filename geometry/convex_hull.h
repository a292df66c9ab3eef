#pragma once
// Extreme points of a 3-D point set (the vertices of its convex hull).
#include <Eigen/Core>

#include <vector>

namespace rrrt::geometry {

/// The vertices of the convex hull of `points`, as a subset of the input.
///
/// Inputs: `points`, any number of finite points (any frame; the output is in
/// the same frame). Output: the hull vertices, each an input point copied
/// bit for bit (no constructed coordinates), without duplicates, sorted
/// lexicographically by (x, y, z), so the result does not depend on the input
/// order.
///
/// Exactness: every decision (equality, collinearity, coplanarity, side of a
/// plane) is an exact predicate (CGAL Epick) on the double coordinates.
/// The output contains every extreme point of the set; in a full-dimensional
/// hull whose facets hold several coplanar input points, CGAL's quickhull may
/// keep a point lying on the hull boundary that is not strictly extreme (a
/// point of the hull either way, so a maximum of a convex function over the
/// output equals its maximum over the hull).
///
/// Degenerate inputs are handled explicitly (CGAL 5.5's convex_hull_3 picks
/// the wrong ends of a collinear set whose first point lies between them):
///   - no points: empty output;
///   - all points equal: that one point;
///   - collinear: the two end points;
///   - coplanar: the vertices of the 2-D hull in that plane.
/// Non-finite coordinates throw InputError.
std::vector<Eigen::Vector3d> convex_hull_vertices(const std::vector<Eigen::Vector3d>& points);

}  // namespace rrrt::geometry

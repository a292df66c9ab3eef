#pragma once
// Closest points between two triangles (or between the points and segments
// degenerate triangles really are), in double.
#include <Eigen/Core>

#include <array>

namespace rrrt::geometry {

/// Corners of one triangle, world frame.
using TriangleCorners = std::array<Eigen::Vector3d, 3>;

/// Closest points of two point sets and their squared distance.
struct ClosestPoints {
  double squared_distance = 0;                  ///< |p - q|^2, scene units squared
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< on the first set
  Eigen::Vector3d q = Eigen::Vector3d::Zero();  ///< on the second set
};

/// Closest point of the segment [a, b] to `x` (a == b allowed); `t` gets the
/// parameter in [0, 1] (0 when a == b).
Eigen::Vector3d closest_point_on_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                         double* t = nullptr);

/// Closest point of the triangle `t` to `x`. Zero-area triangles are handled
/// as the union of their edges (never a division by zero).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& x, const TriangleCorners& t);

/// Closest points of the segments [p0, p1] and [q0, q1] (zero length and
/// parallel segments allowed; for parallel segments one closest pair of the
/// many). `s` and `t` (optional) get the parameters in [0, 1] of the closest
/// points along each segment (exactly 0 or 1 at an endpoint).
ClosestPoints closest_points_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                      const Eigen::Vector3d& q1, double* s = nullptr, double* t = nullptr);

/// Closest points of two triangles, in floating point.
///
/// Assumes the triangles are disjoint (the caller decides intersection with
/// an exact predicate): the result is then the minimum over the six
/// vertex-triangle and nine edge-edge closest pairs, which is the distance of
/// two disjoint convex sets. For intersecting triangles the value is not 0
/// in general. Rounding: the distance carries an absolute error of a few
/// units of roundoff times the coordinates' magnitude. Degenerate triangles
/// are fine (their edges and vertices are what they are).
ClosestPoints closest_points_disjoint_triangles(const TriangleCorners& a, const TriangleCorners& b);

}  // namespace rrrt::geometry

#pragma once
// The exact collinearity test behind a plain function (no CGAL types), for
// geometry/mesh_stats.cpp.
#include <Eigen/Core>

namespace rrrt::geometry::cgal {

/// True exactly when p, q and r lie on one line (including when two or all
/// three coincide): CGAL's collinear() with filtered exact predicates
/// (Epick), so the answer is exact for the given doubles: a triangle that
/// is a sliver of area 1e-300 is not collinear, one whose corners are
/// collinear only after rounding a construction would be judged on the
/// doubles given. Coordinates must be finite.
bool exactly_collinear(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r);

}  // namespace rrrt::geometry::cgal

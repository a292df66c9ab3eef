#pragma once
// A conservative lower bound on the distance between two oriented boxes.
//
// Internal to geometry/cgal/ (Eigen only): the distance and contact queries
// prune box pairs with it.
#include "geometry/cgal/obb_tree.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace rrrt::geometry::cgal {

/// A lower bound (scene units, >= 0) on the Euclidean distance between the
/// point sets of boxes `a` and `b` (same frame): the largest of the gap of
/// the two circumscribed balls and the gaps along the six face axes (any
/// unit axis separating two sets by g proves their distance >= g), less
/// `margin`, the rounding bound of the projections (rounding_margin()). 0
/// when the boxes may touch. Skips the nine edge-cross axes of the overlap
/// test: they need normalizing and rarely tighten a distance bound.
inline double obb_distance_lower_bound(const Obb& a, const Obb& b, double margin) {
  const Eigen::Vector3d d = b.center - a.center;
  double best = d.norm() - a.radius - b.radius;
  Eigen::Matrix3d r;
  r.noalias() = a.axes.transpose() * b.axes;
  const Eigen::Vector3d tt = a.axes.transpose() * d;
  const Eigen::Matrix3d ar = r.cwiseAbs();
  for (int i = 0; i < 3; ++i) best = std::max(best, std::abs(tt[i]) - a.half[i] - ar.row(i).dot(b.half));
  for (int j = 0; j < 3; ++j) best = std::max(best, std::abs(tt.dot(r.col(j))) - ar.col(j).dot(a.half) - b.half[j]);
  return std::max(0.0, best - margin);
}

}  // namespace rrrt::geometry::cgal

#pragma once
// Separating axes of two oriented boxes: a conservative lower bound on their
// distance, and how far one may move before they can meet.
//
// Internal to geometry/cgal/ (Eigen only): the distance, contact and
// clearance queries prune box pairs with them.
#include "geometry/cgal/obb_tree.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrrt::geometry::cgal {

/// Visits the separating axes of boxes `a` and `b` (same frame): the
/// circumscribed balls' gap, the centres' direction (the boxes' extents
/// projected on it; its rounding is allowed for twice), the six face axes
/// and the nine edge-cross axes (normalized; skipped when nearly parallel
/// axes make the cross product shorter than 1e-3). For each, visit(gap,
/// along) gets a lower bound on the gap between the boxes along that unit
/// axis n, less the rounding `margin` of the projections (scaled with the
/// normalization), and n . sweep (0 when `sweep` is null); it returns true
/// to stop.
template <class Visit>
void visit_separating_axes(const Obb& a, const Obb& b, double margin, const Eigen::Vector3d* sweep, Visit&& visit) {
  const Eigen::Vector3d d = b.center - a.center;
  const double dn = d.norm();
  const double d_along = sweep != nullptr && dn > 0 ? d.dot(*sweep) / dn : 0.0;
  if (visit(dn - a.radius - b.radius - margin, d_along)) return;
  Eigen::Matrix3d r;
  r.noalias() = a.axes.transpose() * b.axes;
  const Eigen::Vector3d tt = a.axes.transpose() * d;
  const Eigen::Vector3d sa = sweep != nullptr ? Eigen::Vector3d(a.axes.transpose() * *sweep) : Eigen::Vector3d::Zero();
  const Eigen::Matrix3d ar = r.cwiseAbs();
  if (dn > 0) {
    const double extent = (a.half.dot(tt.cwiseAbs()) + b.half.dot((r.transpose() * tt).cwiseAbs())) / dn;
    if (visit(dn - extent - 2 * margin * (1 + 1e-9) - 1e-12 * dn, d_along)) return;
  }
  for (int i = 0; i < 3; ++i)
    if (visit(std::abs(tt[i]) - a.half[i] - ar.row(i).dot(b.half) - margin, sa[i])) return;
  for (int j = 0; j < 3; ++j)
    if (visit(std::abs(tt.dot(r.col(j))) - ar.col(j).dot(a.half) - b.half[j] - margin, sa.dot(r.col(j)))) return;
  // a_i x b_j, unnormalized as in the overlap test (in a's frame e_i x r_j):
  // gap and sweep component e_i . (r_j x sa) are divided by its length.
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const double len2 = 1.0 - r(i, j) * r(i, j);
      if (!(len2 > 1e-6)) continue;  // nearly parallel axes: no useful bound
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double dist = std::abs(tt[i2] * r(i1, j) - tt[i1] * r(i2, j));
      const double ra = a.half[i1] * ar(i2, j) + a.half[i2] * ar(i1, j);
      const double rb = b.half[j1] * ar(i, j2) + b.half[j2] * ar(i, j1);
      const double len = std::sqrt(len2);
      const double along = sweep != nullptr ? r.col(j).cross(sa)[i] / len : 0.0;
      if (visit((dist - ra - rb - margin) / len, along)) return;
    }
  }
}

/// A lower bound (scene units, >= 0) on the Euclidean distance between the
/// point sets of boxes `a` and `b` (same frame): the largest gap over the
/// separating axes (visit_separating_axes; any unit axis separating two
/// sets by g proves their distance >= g), 0 when the boxes may touch. As
/// soon as the bound found so far exceeds `enough`, it is returned (still a
/// valid lower bound): callers that only compare it with a threshold skip
/// the remaining axes.
inline double obb_distance_lower_bound(const Obb& a, const Obb& b, double margin,
                                       double enough = std::numeric_limits<double>::infinity()) {
  double best = 0;
  visit_separating_axes(a, b, margin, nullptr, [&](double gap, double) {
    best = std::max(best, gap);
    return best > enough;
  });
  return best;
}

/// How far box `b` (the posed robot node) may move before it can meet box
/// `a` (an obstacle node), as a multiple of a motion that moves each of b's
/// points, along a unit direction n, by at most need + |n . sweep|: the
/// largest over the separating axes of gap(n) / (need + |n . sweep|). Above
/// 1: the boxes stay apart under every such motion. Returns as soon as it
/// exceeds `enough`. 0 when they may touch already.
inline double obb_motion_reach(const Obb& a, const Obb& b, double margin, double need, const Eigen::Vector3d& sweep,
                               double enough) {
  double best = 0;
  visit_separating_axes(a, b, margin, &sweep, [&](double gap, double along) {
    if (gap > 0) best = std::max(best, gap / (need + std::abs(along)));
    return best > enough;
  });
  return best;
}

}  // namespace rrrt::geometry::cgal

#pragma once
// A conservative lower bound on the distance between two oriented boxes.
//
// Internal to geometry/cgal/ (Eigen only): the distance and contact queries
// prune box pairs with it.
#include "geometry/cgal/obb_tree.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrrt::geometry::cgal {

/// A lower bound (scene units, >= 0) on the Euclidean distance between the
/// point sets of boxes `a` and `b` (same frame): the largest of the gap of
/// the two circumscribed balls, the gap along the centres' direction (the
/// boxes' extents projected on it; its rounding is allowed for twice) and
/// the gaps along the six face axes (any
/// unit axis separating two sets by g proves their distance >= g) and of the
/// nine edge-cross axes (below), less
/// `margin`, the rounding bound of the projections (rounding_margin()). 0
/// when the boxes may touch. The nine edge-cross axes of the overlap test
/// count too, divided by their length (skipped when nearly parallel axes
/// make that length below 1e-3), with the rounding margin scaled alike.
/// As soon as the bound found so far exceeds `enough`, it is returned (still
/// a valid lower bound): callers that only compare it with a threshold skip
/// the remaining axes.
inline double obb_distance_lower_bound(const Obb& a, const Obb& b, double margin,
                                       double enough = std::numeric_limits<double>::infinity()) {
  const Eigen::Vector3d d = b.center - a.center;
  double best = d.norm() - a.radius - b.radius;
  if (best - margin > enough) return best - margin;
  Eigen::Matrix3d r;
  r.noalias() = a.axes.transpose() * b.axes;
  const Eigen::Vector3d tt = a.axes.transpose() * d;
  const Eigen::Matrix3d ar = r.cwiseAbs();
  // The centres' direction, often the best axis for boxes apart diagonally.
  const double dn = d.norm();
  if (dn > 0) {
    const double reach = (a.half.dot(tt.cwiseAbs()) + b.half.dot((r.transpose() * tt).cwiseAbs())) / dn;
    best = std::max(best, dn - reach - margin * (1 + 1e-9) - 1e-12 * dn);
    if (best - margin > enough) return best - margin;
  }
  for (int i = 0; i < 3; ++i) best = std::max(best, std::abs(tt[i]) - a.half[i] - ar.row(i).dot(b.half));
  for (int j = 0; j < 3; ++j) best = std::max(best, std::abs(tt.dot(r.col(j))) - ar.col(j).dot(a.half) - b.half[j]);
  if (best - margin > enough) return best - margin;
  // a_i x b_j, unnormalized as in the overlap test: divide by its length.
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const double len2 = 1.0 - r(i, j) * r(i, j);
      if (!(len2 > 1e-6)) continue;  // nearly parallel axes: no useful bound
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double dist = std::abs(tt[i2] * r(i1, j) - tt[i1] * r(i2, j));
      const double ra = a.half[i1] * ar(i2, j) + a.half[i2] * ar(i1, j);
      const double rb = b.half[j1] * ar(i, j2) + b.half[j2] * ar(i, j1);
      // The projections' rounding (<= margin) is divided by the axis length too.
      best = std::max(best, (dist - ra - rb - margin) / std::sqrt(len2) + margin);
    }
  }
  return std::max(0.0, best - margin);
}

}  // namespace rrrt::geometry::cgal

namespace rrrt::geometry::cgal {

/// How far box `b` (the posed robot node) may move before it can meet box
/// `a` (an obstacle node), as a multiple of a motion that moves each of b's
/// points, along a unit direction n, by at most need + |n . sweep|: the
/// largest over the fifteen separating axes (and the centres' direction) of
/// gap(n) / (need + |n . sweep|), the gap less the rounding `margin` (scaled
/// like obb_distance_lower_bound's). Above 1: the boxes stay apart under
/// every such motion. Returns as soon as it exceeds `enough`. 0 when they
/// may touch already.
inline double obb_motion_reach(const Obb& a, const Obb& b, double margin, double need, const Eigen::Vector3d& sweep,
                               double enough) {
  const Eigen::Vector3d d = b.center - a.center;
  auto ratio = [&](double gap, double along) { return gap > 0 ? gap / (need + std::abs(along)) : 0.0; };
  const double dn = d.norm();
  double best = dn > 0 ? ratio(dn - a.radius - b.radius - margin, d.dot(sweep) / dn) : 0.0;
  if (best > enough) return best;
  Eigen::Matrix3d r;
  r.noalias() = a.axes.transpose() * b.axes;
  const Eigen::Vector3d tt = a.axes.transpose() * d;
  const Eigen::Vector3d sa = a.axes.transpose() * sweep;  // sweep in a's frame
  const Eigen::Matrix3d ar = r.cwiseAbs();
  if (dn > 0) {  // the centres' direction, with the boxes' projected extents
    const double extent = (a.half.dot(tt.cwiseAbs()) + b.half.dot((r.transpose() * tt).cwiseAbs())) / dn;
    best = std::max(best, ratio(dn - extent - margin * (1 + 1e-9) - 1e-12 * dn, d.dot(sweep) / dn));
    if (best > enough) return best;
  }
  for (int i = 0; i < 3; ++i)
    best = std::max(best, ratio(std::abs(tt[i]) - a.half[i] - ar.row(i).dot(b.half) - margin, sa[i]));
  for (int j = 0; j < 3; ++j)
    best = std::max(best, ratio(std::abs(tt.dot(r.col(j))) - ar.col(j).dot(a.half) - b.half[j] - margin,
                                sa.dot(r.col(j))));
  if (best > enough) return best;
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
      // The axis e_i x r_j (a's frame), unnormalized: its sweep component is
      // e_i . (r_j x sa).
      const double along = r.col(j).cross(sa)[i];
      best = std::max(best, ratio((dist - ra - rb - margin) / len, along / len));
    }
  }
  return best;
}

}  // namespace rrrt::geometry::cgal

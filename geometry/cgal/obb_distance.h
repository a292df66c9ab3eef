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

/// Boxes `a` and `b` (same frame) seen from a's frame, and their gaps along
/// the separating axes, without the rounding margin: the one spelling of
/// them that the distance bound and the bounds under motion share.
struct BoxPairFrame {
  const Obb& a;
  const Obb& b;
  Eigen::Vector3d d;   ///< centres' offset, world frame
  double dn;           ///< its length
  Eigen::Matrix3d r;   ///< a's axes^T b's axes
  Eigen::Matrix3d ar;  ///< |r|
  Eigen::Vector3d tt;  ///< the offset in a's frame
  Eigen::Vector3d tb;  ///< and in b's

  BoxPairFrame(const Obb& box_a, const Obb& box_b, const Eigen::Vector3d& offset, double length)
      : a(box_a), b(box_b), d(offset), dn(length) {
    r.noalias() = a.axes.transpose() * b.axes;
    ar = r.cwiseAbs();
    tt = a.axes.transpose() * d;
    tb = r.transpose() * tt;
  }
  /// Along the centres' direction (dn > 0): the boxes' extents projected on
  /// it, its rounding allowed for twice.
  double centre_gap(double margin) const {
    const double extent = (a.half.dot(tt.cwiseAbs()) + b.half.dot(tb.cwiseAbs())) / dn;
    return dn - extent - 2 * margin * (1 + 1e-9) - 1e-12 * dn;
  }
  double face_a_gap(int i) const { return std::abs(tt[i]) - a.half[i] - ar.row(i).dot(b.half); }
  double face_b_gap(int j) const { return std::abs(tb[j]) - ar.col(j).dot(a.half) - b.half[j]; }
  /// Along a_i x b_j, unnormalized (its length is sqrt(1 - r(i, j)^2)), as
  /// in the overlap test.
  double edge_cross_gap(int i, int j) const {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
    return std::abs(tt[i2] * r(i1, j) - tt[i1] * r(i2, j)) - (a.half[i1] * ar(i2, j) + a.half[i2] * ar(i1, j)) -
           (b.half[j1] * ar(i, j2) + b.half[j2] * ar(i, j1));
  }
};

/// Visits the separating axes of boxes `a` and `b` (same frame): the
/// circumscribed balls' gap, the centres' direction (the boxes' extents
/// projected on it; its rounding is allowed for twice), the six face axes
/// and the nine edge-cross axes (normalized; skipped when nearly parallel
/// axes make the cross product shorter than 1e-3). visit(gap, along) gets a
/// lower bound on the gap between the boxes along that unit axis n, less
/// the rounding `margin` of the projections (scaled with the
/// normalization), and the K components n . dirs.col(k); it returns true
/// to stop. The sign of n is arbitrary. Only the axes that separate the
/// boxes (gap > 0) are visited, and the components are computed for those
/// only.
template <int K, class Visit>
void visit_separating_axes(const Obb& a, const Obb& b, double margin, const Eigen::Matrix<double, 3, K>& dirs,
                           Visit&& visit) {
  using Along = Eigen::Matrix<double, K, 1>;
  const Eigen::Vector3d d = b.center - a.center;
  const double dn = d.norm();
  static_assert(K > 0, "the plain distance bound is obb_distance_lower_bound");
  auto take = [&](double gap, auto&& along) { return gap > 0 && visit(gap, Along(along())); };
  // The centres' direction serves two axes: its components computed once.
  Along d_components = Along::Zero();
  if (dn > 0) d_components = dirs.transpose() * d / dn;
  auto d_along = [&] { return d_components; };
  if (take(dn - a.radius - b.radius - margin, d_along)) return;
  const BoxPairFrame f(a, b, d, dn);
  const Eigen::Matrix3d& r = f.r;
  Eigen::Matrix<double, 3, K> sa;
  sa.noalias() = a.axes.transpose() * dirs;
  if (dn > 0 && take(f.centre_gap(margin), d_along)) return;
  for (int i = 0; i < 3; ++i)
    if (take(f.face_a_gap(i) - margin, [&] { return sa.row(i).transpose(); })) return;
  for (int j = 0; j < 3; ++j)
    if (take(f.face_b_gap(j) - margin, [&] { return sa.transpose() * r.col(j); })) return;
  // a_i x b_j, unnormalized as in the overlap test (in a's frame e_i x r_j):
  // gap and components e_i . (r_j x sa_k) are divided by its length.
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const double len2 = 1.0 - r(i, j) * r(i, j);
      if (!(len2 > 1e-6)) continue;  // nearly parallel axes: no useful bound
      const double gap = f.edge_cross_gap(i, j) - margin;
      if (!(gap > 0)) continue;  // not separating (the length is positive)
      const double len = std::sqrt(len2);
      Along along;
      for (int k = 0; k < K; ++k) along[k] = (r(i1, j) * sa(i2, k) - r(i2, j) * sa(i1, k)) / len;
      if (visit(gap / len, along)) return;
    }
  }
}

/// A lower bound (scene units, >= 0) on the Euclidean distance between the
/// point sets of boxes `a` and `b` (same frame): the largest gap over the
/// separating axes of visit_separating_axes (any unit axis separating two
/// sets by g proves their distance >= g), 0 when the boxes may touch. As
/// soon as the bound found so far exceeds `enough`, it is returned (still a
/// valid lower bound): callers that only compare it with a threshold skip
/// the remaining axes. The same axes and gaps as visit_separating_axes, in
/// groups (ball, centres, faces, edge crosses) without a visitor: this is
/// the distance query's inner loop, with the best gap kept in a register
/// (faster than through a visitor; tests/bench/proximity_bench.cpp).
inline double obb_distance_lower_bound(const Obb& a, const Obb& b, double margin,
                                       double enough = std::numeric_limits<double>::infinity()) {
  const Eigen::Vector3d d = b.center - a.center;
  const double dn = d.norm();
  double best = std::max(0.0, dn - a.radius - b.radius - margin);
  if (best > enough) return best;
  const BoxPairFrame f(a, b, d, dn);
  for (int k = 0; k < 3; ++k) best = std::max(best, std::max(f.face_a_gap(k), f.face_b_gap(k)) - margin);
  if (dn > 0) best = std::max(best, f.centre_gap(margin));
  if (best > enough) return best;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double len2 = 1.0 - f.r(i, j) * f.r(i, j);
      const double gap = f.edge_cross_gap(i, j) - margin;
      const double along = gap / std::sqrt(std::max(len2, 1e-6));
      best = std::max(best, len2 > 1e-6 ? along : 0.0);
    }
  }
  return best;
}

/// The largest k in [0, cap] with k linear + k^2 quadratic + k^3 cubic <= gap
/// (all >= 0; infinity-free): the motion scale a gap takes when a window's
/// motion, scaled by k, moves a point toward it by at most that much. For
/// k <= cap the cubic term is at most k^2 cap cubic, which the quadratic
/// root then covers (relative 1e-12 taken off for its rounding).
inline double scaled_motion_reach(double gap, double linear, double quadratic, double cubic, double cap) {
  if (!(gap > 0)) return 0.0;
  const double q = quadratic + cap * cubic;
  double k;
  if (q > 0) {
    k = 2 * gap / (linear + std::sqrt(linear * linear + 4 * q * gap));
  } else {
    k = linear > 0 ? gap / linear : cap;
  }
  return std::min(cap, k * (1 - 1e-12));
}

/// The motion of a posed robot box during a certification window, as a
/// function of u in [-1, 1]: every point r of the box (offset from the
/// robot's origin, world frame) moves by u sweep plus a rotation by u phi
/// about the unit world axis w through the origin, plus an offset of length
/// <= translation. arm bounds |w x r| over the box, coupled = sweep + phi w
/// x (box centre - origin), A_i are the box's axes.
struct BoxMotion {
  double translation = 0;
  double phi = 0;
  double arm = 0;
  /// columns: sweep, coupled, w x A_0, w x A_1, w x A_2 (kept per robot
  /// node: every obstacle node it meets uses them)
  Eigen::Matrix<double, 3, 5> dirs = Eigen::Matrix<double, 3, 5>::Zero();
};

/// Reach caps: a box pair's reach is computed up to kBoxReachCap (beyond,
/// the exact value matters little), the coupled bound's up to kCoupledCap.
constexpr double kBoxReachCap = 2;
constexpr double kCoupledCap = 4;

/// How far box `b` (the posed robot node) may move before it can meet box
/// `a` (an obstacle node), as a multiple k of `motion` (sweep and phi scaled
/// by k): the largest over the separating axes n of two bounds, each valid
/// alone. Isotropic: gap / (translation + |n . sweep| + phi arm). Coupled:
/// a point r moves along n by u n . (sweep + phi w x r) - (u phi -
/// sin(u phi)) n . (w x r) + (1 - cos(u phi)) n . (w x (w x r)): translation
/// and rotation are driven by the same u, so a rotation that undoes the
/// translation's approach (or turns tangentially) costs only the higher
/// orders. n . (w x r) is linear in r: over box b it lies within
/// sum_i half_i |n . (w x A_i)| of its value at the centre (exact for the
/// box; radius |n x w| would bound it for any shape of that radius, and is
/// far larger for a long or flat box whose long side lies along n), so
/// L = translation + |n . coupled| + phi sum_i half_i |n . (w x A_i)|,
/// quadratic phi^2 / 2 arm, cubic phi^3 / 6 arm (scaled_motion_reach).
/// Above 1: the boxes stay apart during the window. Returns as soon as it
/// exceeds `enough`. 0 when they may touch already.
inline double obb_motion_reach(const Obb& a, const Obb& b, double margin, const BoxMotion& motion, double enough) {
  double best = 0;
  if (!(motion.phi > 0) && motion.translation > 0 && motion.dirs.col(0).isZero(0)) {
    // No motion but the offset (a plain tolerance query): the distance bound.
    return obb_distance_lower_bound(a, b, margin, enough * motion.translation) / motion.translation;
  }
  if (!(motion.phi > 0)) {
    // Translation only: the coupled bound is the isotropic one (one
    // projection per axis instead of three).
    const Eigen::Matrix<double, 3, 1> sweep = motion.dirs.col(0);
    visit_separating_axes<1>(a, b, margin, sweep, [&](double gap, const Eigen::Matrix<double, 1, 1>& along) {
      best = std::max(best, gap / (motion.translation + std::abs(along[0])));
      return best > enough;
    });
    return best;
  }
  const double isotropic_need = motion.translation + motion.phi * motion.arm;
  const double phi2 = motion.phi * motion.phi;
  const double quadratic = 0.5 * phi2 * motion.arm * (1 + 1e-12);
  const double cubic = phi2 * motion.phi * motion.arm / 6 * (1 + 1e-12);
  // Rounding of the projections and of the inflated sweep and phi.
  const double slack = 1e-8 * (motion.dirs.col(0).norm() + motion.phi * (motion.arm + b.half.sum()));
  using Along = Eigen::Matrix<double, 5, 1>;
  visit_separating_axes<5>(a, b, margin, motion.dirs, [&](double gap, const Along& along) {
    best = std::max(best, gap / (isotropic_need + std::abs(along[0])));
    if (best > enough) return true;
    const double turn = b.half.dot(along.tail<3>().cwiseAbs());
    const double linear = (motion.translation + std::abs(along[1]) + motion.phi * turn + slack) * (1 + 1e-12);
    best = std::max(best, scaled_motion_reach(gap, linear, quadratic, cubic, kCoupledCap));
    return best > enough;
  });
  return best;
}

}  // namespace rrrt::geometry::cgal

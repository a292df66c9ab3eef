// The brute-force exact reference (ground truth) on CGAL's Epeck kernel.
//
// Everything after Pose::apply is exact rational arithmetic: the kernel's
// lazy numbers decide comparisons by intervals and fall back to exact
// rationals when the intervals cannot. The one double-only step is a box
// prune whose bound is rounded conservatively (it never skips a pair that
// could hold the minimum).
#include "geometry/exact_reference.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace rrrt::geometry {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using EP = EK::Point_3;
using EV = EK::Vector_3;
using ES = EK::Segment_3;
using ET = EK::Triangle_3;
using FT = EK::FT;

/// A triangle as what it really is.
struct Prim {
  enum Kind { kPoint, kSegment, kTriangle } kind = kPoint;
  std::array<EP, 3> p;
  Eigen::Vector3d lo, hi;  // double bounds of the corners (exact: min/max of inputs)
  ET triangle() const { return ET(p[0], p[1], p[2]); }
  ES segment() const { return ES(p[0], p[1]); }
};

EP to_exact(const Eigen::Vector3d& v) { return EP(v.x(), v.y(), v.z()); }

Prim classify(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Prim out;
  out.lo = a.cwiseMin(b).cwiseMin(c);
  out.hi = a.cwiseMax(b).cwiseMax(c);
  const EP pa = to_exact(a), pb = to_exact(b), pc = to_exact(c);
  if (!CGAL::collinear(pa, pb, pc)) {
    out.kind = Prim::kTriangle;
    out.p = {pa, pb, pc};
    return out;
  }
  if (pa == pb && pb == pc) {
    out.kind = Prim::kPoint;
    out.p = {pa, pa, pa};
    return out;
  }
  // Collinear: the segment between the two corners farthest apart.
  out.kind = Prim::kSegment;
  const FT dab = CGAL::squared_distance(pa, pb), dbc = CGAL::squared_distance(pb, pc),
           dca = CGAL::squared_distance(pc, pa);
  if (dab >= dbc && dab >= dca)
    out.p = {pa, pb, pb};
  else if (dbc >= dca)
    out.p = {pb, pc, pc};
  else
    out.p = {pc, pa, pa};
  return out;
}

bool intersect(const Prim& x, const Prim& y) {
  if (x.kind > y.kind) return intersect(y, x);
  switch (x.kind) {
    case Prim::kPoint:
      switch (y.kind) {
        case Prim::kPoint: return x.p[0] == y.p[0];
        case Prim::kSegment: return y.segment().has_on(x.p[0]);
        case Prim::kTriangle: return y.triangle().has_on(x.p[0]);
      }
      break;
    case Prim::kSegment:
      if (y.kind == Prim::kSegment) return CGAL::do_intersect(x.segment(), y.segment());
      return CGAL::do_intersect(x.segment(), y.triangle());
    case Prim::kTriangle:
      return CGAL::do_intersect(x.triangle(), y.triangle());
  }
  return false;
}

/// Squared distance of two disjoint primitives: for disjoint convex sets the
/// minimum is attained with one side at a vertex or both on edges.
FT disjoint_squared_distance(const Prim& x, const Prim& y) {
  if (x.kind > y.kind) return disjoint_squared_distance(y, x);
  switch (x.kind) {
    case Prim::kPoint:
      switch (y.kind) {
        case Prim::kPoint: return CGAL::squared_distance(x.p[0], y.p[0]);
        case Prim::kSegment: return CGAL::squared_distance(x.p[0], y.segment());
        case Prim::kTriangle: return CGAL::squared_distance(x.p[0], y.triangle());
      }
      break;
    case Prim::kSegment:
      if (y.kind == Prim::kSegment) return CGAL::squared_distance(x.segment(), y.segment());
      {
        const ET t = y.triangle();
        FT best = CGAL::squared_distance(x.p[0], t);
        best = (std::min)(best, CGAL::squared_distance(x.p[1], t));
        for (int k = 0; k < 3; ++k)
          best = (std::min)(best, CGAL::squared_distance(x.segment(), ES(y.p[k], y.p[(k + 1) % 3])));
        return best;
      }
    case Prim::kTriangle: {
      const ET tx = x.triangle(), ty = y.triangle();
      FT best = CGAL::squared_distance(x.p[0], ty);
      for (int k = 1; k < 3; ++k) best = (std::min)(best, CGAL::squared_distance(x.p[k], ty));
      for (int k = 0; k < 3; ++k) best = (std::min)(best, CGAL::squared_distance(y.p[k], tx));
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          best = (std::min)(best, CGAL::squared_distance(ES(x.p[i], x.p[(i + 1) % 3]),
                                                         ES(y.p[j], y.p[(j + 1) % 3])));
      return best;
    }
  }
  return FT(0);
}

/// A lower bound (in double, rounded down) of the squared distance between
/// the boxes of two primitives.
double box_squared_distance_lower_bound(const Prim& x, const Prim& y) {
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    double gap = std::max(y.lo[k] - x.hi[k], x.lo[k] - y.hi[k]);
    if (gap <= 0) continue;
    gap = std::nextafter(gap, 0.0);  // the subtraction rounded by at most half an ulp
    sum += gap * gap;
  }
  // Products and sums rounded by at most 3 half-ulps in all.
  return sum * (1.0 - 4 * std::numeric_limits<double>::epsilon());
}

/// Nearest-or-truncated double of an exact non-negative number, and an upper bound.
double to_double_exact(const FT& v) { return CGAL::to_double(CGAL::exact(v)); }

std::vector<Prim> prims_of(const TriangleMesh& mesh, const Pose* pose) {
  std::vector<Eigen::Vector3d> posed(mesh.vertices.size());
  for (std::size_t i = 0; i < posed.size(); ++i)
    posed[i] = pose ? pose->apply(mesh.vertices[i]) : mesh.vertices[i];
  std::vector<Prim> out;
  out.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    out.push_back(classify(posed[static_cast<std::size_t>(t[0])], posed[static_cast<std::size_t>(t[1])],
                           posed[static_cast<std::size_t>(t[2])]));
  return out;
}

std::vector<Eigen::Vector3d> used_vertices(const TriangleMesh& mesh, const Pose* pose) {
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles)
    for (int k : t) used[static_cast<std::size_t>(k)] = 1;
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i]) out.push_back(pose ? pose->apply(mesh.vertices[i]) : mesh.vertices[i]);
  return out;
}

using Key = std::array<double, 3>;
Key key_of(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

bool closed_mod2(const TriangleMesh& mesh, const Pose* pose) {
  if (mesh.triangles.empty()) return false;
  std::map<std::pair<Key, Key>, int> edges;
  bool any = false;
  for (const auto& t : mesh.triangles) {
    std::array<Eigen::Vector3d, 3> c;
    for (int k = 0; k < 3; ++k)
      c[static_cast<std::size_t>(k)] = pose ? pose->apply(mesh.vertices[static_cast<std::size_t>(t[k])])
                                            : mesh.vertices[static_cast<std::size_t>(t[k])];
    if (CGAL::collinear(to_exact(c[0]), to_exact(c[1]), to_exact(c[2]))) continue;
    any = true;
    for (int k = 0; k < 3; ++k) {
      Key a = key_of(c[static_cast<std::size_t>(k)]), b = key_of(c[static_cast<std::size_t>((k + 1) % 3)]);
      if (b < a) std::swap(a, b);
      edges[{a, b}] ^= 1;
    }
  }
  if (!any) return false;
  for (const auto& e : edges)
    if (e.second != 0) return false;
  return true;
}

/// Exact ray parity of `p` against the non-degenerate triangles of a closed
/// soup. `p` must not lie on the soup (the caller has ruled out contact).
bool inside_closed(const std::vector<Prim>& prims, const Eigen::Vector3d& point) {
  const EP p = to_exact(point);
  for (int attempt = 0; attempt < 64; ++attempt) {
    // Directions with small-integer, pairwise unrelated components: a ray
    // meeting an edge or lying in a face plane is rare and simply retried.
    const EV d(FT(1000 + 17 * attempt), FT(271 + 31 * attempt * attempt % 577), FT(-389 + 43 * attempt));
    const EK::Ray_3 ray(p, d);
    const EP far = p + d;
    bool degenerate = false;
    int crossings = 0;
    for (const Prim& t : prims) {
      if (t.kind != Prim::kTriangle) continue;
      const ET tri = t.triangle();
      if (!CGAL::do_intersect(ray, tri)) continue;
      if (CGAL::orientation(t.p[0], t.p[1], t.p[2], p) == CGAL::COPLANAR &&
          CGAL::orientation(t.p[0], t.p[1], t.p[2], far) == CGAL::COPLANAR) {
        degenerate = true;
        break;
      }
      for (int k = 0; k < 3 && !degenerate; ++k)
        if (CGAL::do_intersect(ray, ES(t.p[static_cast<std::size_t>(k)], t.p[static_cast<std::size_t>((k + 1) % 3)])))
          degenerate = true;
      if (degenerate) break;
      ++crossings;
    }
    if (!degenerate) return (crossings % 2) == 1;
  }
  return false;  // unreachable in practice: 64 directions all degenerate
}

}  // namespace

ExactReference exact_reference(const Scene& scene, const Pose& pose, bool containment) {
  ExactReference out;
  const std::vector<Prim> robot = prims_of(scene.robot, &pose);
  std::vector<std::vector<Prim>> obstacles;
  for (const auto& o : scene.obstacles) obstacles.push_back(prims_of(o, nullptr));

  bool have_best = false;
  FT best(0);
  double best_upper = std::numeric_limits<double>::infinity();
  for (std::size_t oi = 0; oi < obstacles.size(); ++oi) {
    for (std::size_t ti = 0; ti < obstacles[oi].size(); ++ti) {
      const Prim& t = obstacles[oi][ti];
      for (std::size_t ri = 0; ri < robot.size(); ++ri) {
        const Prim& r = robot[ri];
        const double lb = box_squared_distance_lower_bound(r, t);
        if (lb == 0 && intersect(r, t)) {
          out.in_collision = true;
          out.squared_distance = 0;
          out.pair = {static_cast<int>(oi), static_cast<int>(ti), static_cast<int>(ri)};
          return out;
        }
        if (have_best && lb > best_upper) continue;
        const FT d = disjoint_squared_distance(r, t);
        if (!have_best || d < best) {
          have_best = true;
          best = d;
          best_upper = std::nextafter(to_double_exact(d), std::numeric_limits<double>::infinity());
          out.pair = {static_cast<int>(oi), static_cast<int>(ti), static_cast<int>(ri)};
        }
      }
    }
  }
  out.squared_distance = have_best ? to_double_exact(best) : std::numeric_limits<double>::infinity();

  if (containment) {
    auto contain = [&](const TriangleMesh& outer, const std::vector<Prim>& outer_prims, const Pose* outer_pose,
                       const TriangleMesh& inner, const Pose* inner_pose) {
      if (!closed_mod2(outer, outer_pose)) return false;
      const auto points = used_vertices(inner, inner_pose);
      // Surfaces are disjoint here, so each connected piece of the inner
      // mesh is wholly in or out: every vertex is tested (brute force).
      for (const auto& p : points)
        if (inside_closed(outer_prims, p)) return true;
      return false;
    };
    for (std::size_t oi = 0; oi < obstacles.size() && !out.in_collision; ++oi) {
      if (contain(scene.obstacles[oi], obstacles[oi], nullptr, scene.robot, &pose) ||
          contain(scene.robot, robot, &pose, scene.obstacles[oi], nullptr)) {
        out.in_collision = true;
        out.by_containment = true;
        out.squared_distance = 0;
        out.pair = TrianglePair{};
        out.pair.obstacle = static_cast<int>(oi);
      }
    }
  }
  return out;
}

double exact_triangle_squared_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                       const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                                       const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  const Prim x = classify(a0, a1, a2), y = classify(b0, b1, b2);
  if (intersect(x, y)) return 0;
  return to_double_exact(disjoint_squared_distance(x, y));
}

bool exact_mesh_is_closed(const TriangleMesh& mesh) { return closed_mod2(mesh, nullptr); }

}  // namespace rrrt::geometry

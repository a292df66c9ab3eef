// The brute-force exact reference (ground truth) on CGAL's Epeck kernel.
//
// Everything after Pose::apply is exact rational arithmetic: the kernel's
// lazy numbers decide comparisons by intervals and fall back to exact
// rationals when the intervals cannot. The one double-only step is a box
// prune whose bound is rounded conservatively (it never skips a pair that
// could hold the minimum).
#include "geometry/exact_reference.h"

#include "geometry/cgal/rigid_map.h"
#include "geometry/cgal/soup_topology.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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

/// Poses a body-frame robot point the way the exact backend does (RigidMap:
/// the same doubles, bit for bit).
Eigen::Vector3d pose_point(const Pose& pose, const Eigen::Vector3d& v) {
  return cgal::RigidMap::from_pose(pose).apply(v);
}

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
    case Prim::kTriangle: return CGAL::do_intersect(x.triangle(), y.triangle());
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
          best = (std::min)(best, CGAL::squared_distance(ES(x.p[i], x.p[(i + 1) % 3]), ES(y.p[j], y.p[(j + 1) % 3])));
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
    posed[i] = pose ? pose_point(*pose, mesh.vertices[i]) : mesh.vertices[i];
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
    if (used[i]) out.push_back(pose ? pose_point(*pose, mesh.vertices[i]) : mesh.vertices[i]);
  return out;
}

/// A closed triangle with its winding weight.
struct Weighted {
  Prim prim;
  int weight = 0;
};

/// The weighted triangles of `mesh`'s closed components (posed by `pose`
/// when given). Which components are closed and each copy's weight is the
/// backend's rule (cgal::analyze_soup, on the mesh as given: posing keeps
/// the topology); the geometry below is computed independently.
std::vector<Weighted> closed_part(const TriangleMesh& mesh, const Pose* pose) {
  const cgal::SoupTopology topo = cgal::analyze_soup(mesh);
  std::vector<Weighted> out;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const int w = topo.winding_weight[f];
    if (w == 0) continue;
    std::array<Eigen::Vector3d, 3> c;
    for (int k = 0; k < 3; ++k) {
      const auto& v = mesh.vertices[static_cast<std::size_t>(mesh.triangles[f][static_cast<std::size_t>(k)])];
      c[static_cast<std::size_t>(k)] = pose ? pose_point(*pose, v) : v;
    }
    out.push_back({classify(c[0], c[1], c[2]), w});
  }
  return out;
}

/// Exact winding number of the closed triangles `prims` about `point`,
/// along a ray; nonzero means inside. `point` must not lie on them (the
/// caller has ruled out contact). Rays meeting an edge, a vertex or lying in
/// a face's plane are replaced by another.
bool inside_closed(const std::vector<Weighted>& prims, const Eigen::Vector3d& point) {
  if (prims.empty()) return false;
  const EP p = to_exact(point);
  for (int attempt = 0; attempt < 64; ++attempt) {
    // Directions with small-integer, pairwise unrelated components.
    const EV d(FT(1000 + 17 * attempt), FT(271 + 31 * attempt * attempt % 577), FT(-389 + 43 * attempt));
    const EK::Ray_3 ray(p, d);
    const EP far = p + d;
    bool degenerate = false;
    int winding = 0;
    for (const Weighted& wt : prims) {
      const Prim& t = wt.prim;
      if (t.kind != Prim::kTriangle) continue;
      const ET tri = t.triangle();
      if (!CGAL::do_intersect(ray, tri)) continue;
      const CGAL::Orientation side = CGAL::orientation(t.p[0], t.p[1], t.p[2], p);
      if (side == CGAL::COPLANAR && CGAL::orientation(t.p[0], t.p[1], t.p[2], far) == CGAL::COPLANAR) {
        degenerate = true;
        break;
      }
      for (int k = 0; k < 3 && !degenerate; ++k)
        if (CGAL::do_intersect(ray, ES(t.p[static_cast<std::size_t>(k)], t.p[static_cast<std::size_t>((k + 1) % 3)])))
          degenerate = true;
      if (degenerate) break;
      winding += wt.weight * (side == CGAL::POSITIVE ? 1 : -1);
    }
    if (!degenerate) return winding != 0;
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
    // Surfaces are disjoint here, so each connected piece of one mesh lies
    // wholly in or out of the other's solid: every vertex is tested anyway
    // (brute force).
    const std::vector<Weighted> robot_solid = closed_part(scene.robot, &pose);
    const auto robot_points = used_vertices(scene.robot, &pose);
    for (std::size_t oi = 0; oi < obstacles.size() && !out.in_collision; ++oi) {
      bool inside = false;
      const std::vector<Weighted> solid = closed_part(scene.obstacles[oi], nullptr);
      for (const auto& p : robot_points) inside = inside || inside_closed(solid, p);
      for (const auto& p : used_vertices(scene.obstacles[oi], nullptr))
        inside = inside || inside_closed(robot_solid, p);
      if (inside) {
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

double exact_triangle_squared_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                                       const Eigen::Vector3d& b0, const Eigen::Vector3d& b1,
                                       const Eigen::Vector3d& b2) {
  const Prim x = classify(a0, a1, a2), y = classify(b0, b1, b2);
  if (intersect(x, y)) return 0;
  return to_double_exact(disjoint_squared_distance(x, y));
}

bool exact_mesh_is_closed(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  const cgal::SoupTopology topo = cgal::analyze_soup(mesh);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    if (!topo.closed[static_cast<std::size_t>(topo.component[f])]) return false;
  return true;
}

}  // namespace rrrt::geometry

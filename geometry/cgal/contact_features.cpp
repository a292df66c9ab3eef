#include "geometry/cgal/contact_features.h"

#include "geometry/mesh.h"
#include "geometry/triangle_distance.h"

#include <CGAL/intersections.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace rrrt::geometry::cgal {
namespace {

Eigen::Vector3d vec(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

int sign_of(CGAL::Orientation o) { return o == CGAL::POSITIVE ? 1 : (o == CGAL::NEGATIVE ? -1 : 0); }

/// Unit vector along `v`, or `fallback` when v is zero (never NaN).
Eigen::Vector3d unit_or(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const double n = v.norm();
  return n > 0 && std::isfinite(n) ? Eigen::Vector3d(v / n) : fallback;
}

/// The closest point of a feature set to `x`, and which feature holds it.
struct Nearest {
  enum Where { kFace, kEdge, kVertex } where = kVertex;
  int index = 0;  ///< edge slot (kEdge) or vertex slot (kVertex)
  Eigen::Vector3d point;
  double distance = 0;
};

Nearest nearest_feature(const FeatureSet& f, const Eigen::Vector3d& x, bool skip_face = false) {
  Nearest best;
  best.distance = -1;
  if (f.face && !skip_face) {
    const Eigen::Vector3d a = vec(f.corner[0]), b = vec(f.corner[1]), c = vec(f.corner[2]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double nn = n.squaredNorm();
    if (nn > 0 && (b - a).cross(x - a).dot(n) >= 0 && (c - b).cross(x - b).dot(n) >= 0 &&
        (a - c).cross(x - c).dot(n) >= 0) {
      best.where = Nearest::kFace;
      best.point = x - ((x - a).dot(n) / nn) * n;
      best.distance = (x - best.point).norm();
      return best;
    }
  }
  for (int k = 0; k < f.num_edges; ++k) {
    double t = 0;
    const Eigen::Vector3d p =
        closest_point_on_segment(x, vec(f.corner[static_cast<std::size_t>(f.edge[static_cast<std::size_t>(k)][0])]),
                                 vec(f.corner[static_cast<std::size_t>(f.edge[static_cast<std::size_t>(k)][1])]), &t);
    const double d = (x - p).norm();
    if (best.distance < 0 || d < best.distance) {
      best.distance = d;
      best.point = p;
      if (t > 0 && t < 1) {
        best.where = Nearest::kEdge;
        best.index = k;
      } else {
        best.where = Nearest::kVertex;
        // The endpoint's vertex slot.
        const int corner = f.edge[static_cast<std::size_t>(k)][t == 0 ? 0 : 1];
        for (int v = 0; v < f.num_vertices; ++v)
          if (f.vertex[static_cast<std::size_t>(v)] == corner) best.index = v;
      }
    }
  }
  if (best.distance < 0) {  // a point
    best.where = Nearest::kVertex;
    best.index = 0;
    best.point = vec(f.corner[static_cast<std::size_t>(f.vertex[0])]);
    best.distance = (x - best.point).norm();
  }
  return best;
}

Eigen::Vector3d face_normal(const FeatureSet& f) {
  const Eigen::Vector3d a = vec(f.corner[0]), b = vec(f.corner[1]), c = vec(f.corner[2]);
  return unit_or((b - a).cross(c - a), Eigen::Vector3d::UnitZ());
}

/// A fallback direction for touching point pairs: a face normal of either
/// side, else +z.
Eigen::Vector3d fallback_normal(const FeatureSet& robot, const FeatureSet& obstacle) {
  if (obstacle.face) return face_normal(obstacle);
  if (robot.face) return face_normal(robot);
  return Eigen::Vector3d::UnitZ();
}

/// A feature set's axis-aligned bounds and, for a face that is not a
/// sliver, its plane, both grown by `margin`: a point or segment outside
/// them is farther than the margin from every feature of the set, so its
/// closest points need not be computed.
struct GrownBounds {
  Bounds3 box;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit; zero: no plane test
  double offset = 0, margin;
  GrownBounds(const FeatureSet& f, double grow) : margin(grow) {
    const Eigen::Vector3d a = vec(f.corner[0]), b = vec(f.corner[1]), c = vec(f.corner[2]);
    box.min = a.cwiseMin(b).cwiseMin(c).array() - margin;
    box.max = a.cwiseMax(b).cwiseMax(c).array() + margin;
    // A sliver's normal is too uncertain in direction (sin of its smallest
    // angle below 1e-6) for the plane to prove a distance.
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (f.face && n.squaredNorm() > 1e-12 * (b - a).squaredNorm() * (c - a).squaredNorm()) {
      normal = n.normalized();
      offset = normal.dot(a);
    }
  }
  double gap(const Eigen::Vector3d& p) const { return normal.dot(p) - offset; }
  bool excludes(const Eigen::Vector3d& p) const { return !box.contains(p) || std::abs(gap(p)) > margin; }
  /// Whether the segment (p, q) lies wholly beyond one face of the bounds
  /// or on one side of the plane, beyond the margin.
  bool excludes(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const {
    if ((p.array().max(q.array()) < box.min.array()).any() || (p.array().min(q.array()) > box.max.array()).any())
      return true;
    const double gp = gap(p), gq = gap(q);
    return (gp > margin && gq > margin) || (gp < -margin && gq < -margin);
  }
};

/// The margin beyond which nothing is within eps, whatever the rounding of
/// the closest-point arithmetic and of the bounds (about 1e-16 of the
/// coordinates; a non-sliver plane's direction to 1e-10): the prefilter
/// below only skips pairs that the distance test would reject.
double prefilter_margin(const FeatureSet& a, const FeatureSet& b, double eps) {
  double scale = 1;
  for (const FeatureSet* f : {&a, &b})
    for (const Point& c : f->corner) scale = std::max({scale, std::abs(c.x()), std::abs(c.y()), std::abs(c.z())});
  return eps + 1e-9 * scale;
}

/// `vertex_side` is the set holding the vertex; `other` the one holding the
/// nearest feature. robot_is_vertex: whether the vertex is the robot's.
void vertex_against(const FeatureSet& vertex_side, int v, const FeatureSet& other, const GrownBounds& other_bounds,
                    bool robot_is_vertex, const TrianglePair& ids, double eps, std::vector<ContactPair>& out) {
  const int slot = vertex_side.vertex[static_cast<std::size_t>(v)];
  const Point& P = vertex_side.corner[static_cast<std::size_t>(slot)];
  const Eigen::Vector3d x = vec(P);
  if (other_bounds.excludes(x)) return;
  Nearest near = nearest_feature(other, x);
  if (near.where == Nearest::kFace &&
      CGAL::orientation(other.corner[0], other.corner[1], other.corner[2], P) == CGAL::COPLANAR &&
      !Triangle(other.corner[0], other.corner[1], other.corner[2]).has_on(P)) {
    // In the face's plane but exactly outside the face (the double prism
    // test could not tell): the nearest feature is on the boundary.
    near = nearest_feature(other, x, true);
  }
  if (!(near.distance <= eps)) return;

  ContactPair c;
  c.triangles = ids;
  const Eigen::Vector3d& robot_pt = robot_is_vertex ? x : near.point;
  const Eigen::Vector3d& obstacle_pt = robot_is_vertex ? near.point : x;
  c.robot_point = robot_pt;
  c.obstacle_point = obstacle_pt;
  std::array<int, 3> vertex_feature{vertex_side.id[static_cast<std::size_t>(slot)], kNone, kNone};
  std::array<int, 3> other_feature{kNone, kNone, kNone};

  if (near.where == Nearest::kFace) {
    c.kind = robot_is_vertex ? FeatureKind::VertexFace : FeatureKind::FaceVertex;
    other_feature = other.id;
    const int s = sign_of(CGAL::orientation(other.corner[0], other.corner[1], other.corner[2], P));
    c.exact_side = s;
    const Eigen::Vector3d m = face_normal(other);  // the face's own oriented normal
    // n points from the obstacle feature toward the robot's free side.
    const Eigen::Vector3d toward_vertex = s >= 0 ? m : Eigen::Vector3d(-m);
    c.normal = robot_is_vertex ? toward_vertex : Eigen::Vector3d(-toward_vertex);
    c.separation = s == 0 ? 0.0 : std::abs(m.dot(x - vec(other.corner[0])));
  } else {
    if (near.where == Nearest::kEdge) {
      const auto& e = other.edge[static_cast<std::size_t>(near.index)];
      other_feature = {other.id[static_cast<std::size_t>(e[0])], other.id[static_cast<std::size_t>(e[1])], kNone};
      c.kind = robot_is_vertex ? FeatureKind::VertexEdge : FeatureKind::EdgeVertex;
      const Point& a = other.corner[static_cast<std::size_t>(e[0])];
      const Point& b = other.corner[static_cast<std::size_t>(e[1])];
      const bool on = CGAL::collinear(a, b, P) && CGAL::collinear_are_ordered_along_line(a, P, b);
      c.exact_side = on ? 0 : 1;
    } else {
      const Point& q = other.corner[static_cast<std::size_t>(other.vertex[static_cast<std::size_t>(near.index)])];
      other_feature = {other.id[static_cast<std::size_t>(other.vertex[static_cast<std::size_t>(near.index)])], kNone,
                       kNone};
      c.kind = FeatureKind::VertexVertex;
      c.exact_side = q == P ? 0 : 1;
    }
    c.separation = c.exact_side == 0 ? 0.0 : (robot_pt - obstacle_pt).norm();
    c.normal = unit_or(robot_pt - obstacle_pt,
                       robot_is_vertex ? fallback_normal(other, vertex_side) : fallback_normal(vertex_side, other));
  }
  c.robot_feature = robot_is_vertex ? vertex_feature : other_feature;
  c.obstacle_feature = robot_is_vertex ? other_feature : vertex_feature;
  out.push_back(c);
}

}  // namespace

FeatureSet make_feature_set(const std::array<Point, 3>& corners, const std::array<int, 3>& ids) {
  FeatureSet f;
  f.corner = corners;
  f.id = ids;
  const Point& a = corners[0];
  const Point& b = corners[1];
  const Point& c = corners[2];
  if (!CGAL::collinear(a, b, c)) {
    f.face = true;
    f.num_vertices = 3;
    f.vertex = {0, 1, 2};
    f.num_edges = 3;
    f.edge = {{{0, 1}, {1, 2}, {2, 0}}};
    return f;
  }
  if (a == b && b == c) {
    f.num_vertices = 1;
    f.vertex = {0, 0, 0};
    return f;
  }
  // Collinear: the two extreme corners (the third lies between them).
  int i = 0, j = 1;
  if (a == b) {
    j = 2;
  } else if (a == c || b == c) {
    j = 1;
  } else if (CGAL::collinear_are_ordered_along_line(a, b, c)) {
    j = 2;
  } else if (CGAL::collinear_are_ordered_along_line(b, a, c)) {
    i = 1;
    j = 2;
  }
  f.num_vertices = 2;
  f.vertex = {i, j, j};
  f.num_edges = 1;
  f.edge[0] = {i, j};
  return f;
}

void collect_contacts(const FeatureSet& robot, const FeatureSet& obstacle, const TrianglePair& ids, double eps,
                      std::vector<ContactPair>& out) {
  const double margin = prefilter_margin(robot, obstacle, eps);
  const GrownBounds robot_bounds(robot, margin), obstacle_bounds(obstacle, margin);
  for (int v = 0; v < robot.num_vertices; ++v) vertex_against(robot, v, obstacle, obstacle_bounds, true, ids, eps, out);
  for (int v = 0; v < obstacle.num_vertices; ++v)
    vertex_against(obstacle, v, robot, robot_bounds, false, ids, eps, out);

  for (int i = 0; i < robot.num_edges; ++i) {
    const auto& er = robot.edge[static_cast<std::size_t>(i)];
    const Point& P0 = robot.corner[static_cast<std::size_t>(er[0])];
    const Point& P1 = robot.corner[static_cast<std::size_t>(er[1])];
    const Eigen::Vector3d p0 = vec(P0), p1 = vec(P1);
    if (obstacle_bounds.excludes(p0, p1)) continue;
    for (int j = 0; j < obstacle.num_edges; ++j) {
      const auto& eo = obstacle.edge[static_cast<std::size_t>(j)];
      const Point& Q0 = obstacle.corner[static_cast<std::size_t>(eo[0])];
      const Point& Q1 = obstacle.corner[static_cast<std::size_t>(eo[1])];
      const Eigen::Vector3d q0 = vec(Q0), q1 = vec(Q1);
      if (robot_bounds.excludes(q0, q1)) continue;
      const Eigen::Vector3d u = (p1 - p0).cross(q1 - q0);
      // Nearly parallel edges have no stable line-line normal; their contact
      // is carried by the vertex pairs at the ends of the overlap.
      if (!(u.squaredNorm() > 1e-12 * (p1 - p0).squaredNorm() * (q1 - q0).squaredNorm())) continue;
      double s = 0, t = 0;
      const ClosestPoints cp = closest_points_segments(p0, p1, q0, q1, &s, &t);
      if (!(s > 0 && s < 1 && t > 0 && t < 1)) continue;  // an endpoint: a vertex pair covers it
      if (!(cp.squared_distance <= eps * eps)) continue;
      ContactPair c;
      c.kind = FeatureKind::EdgeEdge;
      c.triangles = ids;
      c.robot_feature = {robot.id[static_cast<std::size_t>(er[0])], robot.id[static_cast<std::size_t>(er[1])], kNone};
      c.obstacle_feature = {obstacle.id[static_cast<std::size_t>(eo[0])], obstacle.id[static_cast<std::size_t>(eo[1])],
                            kNone};
      c.robot_point = cp.p;
      c.obstacle_point = cp.q;
      const int side = sign_of(CGAL::orientation(Q0, Q1, P0, P1));
      // Coplanar edges that do not meet exactly: the vertex pairs carry it.
      if (side == 0 && !CGAL::do_intersect(Segment(P0, P1), Segment(Q0, Q1))) continue;
      c.exact_side = side;
      const Eigen::Vector3d un = unit_or(u, Eigen::Vector3d::UnitZ());
      c.normal = side >= 0 ? un : Eigen::Vector3d(-un);
      c.separation = side == 0 ? 0.0 : std::abs(un.dot(p0 - q0));
      out.push_back(c);
    }
  }
}

namespace {

using WideKey = ContactKey;
// The same fields in 16 bits each (value + 1), when every one fits: the
// same order, compared in two steps.
using PackedKey = std::pair<std::uint64_t, std::uint64_t>;

template <class Key>
struct Proxy {
  Key key;
  double separation;
  std::size_t index;
};

// Sorts by key, drops repeated keys, sorts stably by separation and keeps
// the first `max_pairs`; returns whether any were dropped for the limit.
template <class Key>
bool order_pairs(std::vector<Proxy<Key>>& proxies, std::size_t max_pairs) {
  std::stable_sort(proxies.begin(), proxies.end(),
                   [](const Proxy<Key>& a, const Proxy<Key>& b) { return a.key < b.key; });
  proxies.erase(std::unique(proxies.begin(), proxies.end(),
                            [](const Proxy<Key>& a, const Proxy<Key>& b) { return a.key == b.key; }),
                proxies.end());
  std::stable_sort(proxies.begin(), proxies.end(),
                   [](const Proxy<Key>& a, const Proxy<Key>& b) { return a.separation < b.separation; });
  if (proxies.size() <= max_pairs) return false;
  proxies.resize(max_pairs);
  return true;
}

template <class Key>
bool finish_with(const std::vector<WideKey>& keys, std::vector<ContactPair>& pairs, std::size_t max_pairs,
                 Key (*make)(const WideKey&)) {
  static thread_local std::vector<Proxy<Key>> proxies;
  static thread_local std::vector<ContactPair> kept;
  proxies.clear();
  for (std::size_t i = 0; i < pairs.size(); ++i) proxies.push_back({make(keys[i]), pairs[i].separation, i});
  const bool truncated = order_pairs(proxies, max_pairs);
  kept.clear();
  for (const Proxy<Key>& p : proxies) kept.push_back(pairs[p.index]);
  pairs.swap(kept);
  return truncated;
}

WideKey as_wide(const WideKey& k) { return k; }

PackedKey as_packed(const WideKey& k) {
  auto field = [&k](std::size_t i) { return static_cast<std::uint64_t>(k[i] + 1); };
  return {field(0) << 48 | field(1) << 32 | field(2) << 16 | field(3),
          field(4) << 48 | field(5) << 32 | field(6) << 16 | field(7)};
}

}  // namespace

ContactKey contact_key(const ContactPair& c) {
  auto r = c.robot_feature, o = c.obstacle_feature;
  // Edges are the same feature either way round.
  if ((c.kind == FeatureKind::EdgeEdge || c.kind == FeatureKind::EdgeVertex) && r[1] < r[0]) std::swap(r[0], r[1]);
  if ((c.kind == FeatureKind::EdgeEdge || c.kind == FeatureKind::VertexEdge) && o[1] < o[0]) std::swap(o[0], o[1]);
  return {static_cast<int>(c.kind), r[0], r[1], r[2], c.triangles.obstacle, o[0], o[1], o[2]};
}

void ClosestContacts::offer(const ContactPair& pair) {
  // Full and no nearer than the farthest held: neither a new entry nor a
  // nearer copy of a held one.
  if (full() && !(pair.separation < worst_)) return;
  const ContactKey key = contact_key(pair);
  for (Entry& e : entries_)
    if (e.key == key) {
      if (pair.separation >= e.separation) return;
      e.separation = pair.separation;  // a duplicate nearer by rounding: keep the nearer
      worst_ = 0;
      for (const Entry& x : entries_) worst_ = std::max(worst_, x.separation);
      return;
    }
  if (!full()) {
    entries_.push_back({key, pair.separation});
    worst_ = std::max(worst_, pair.separation);
    return;
  }
  // Replaces the farthest entry, then finds the new farthest.
  std::size_t far = 0;
  for (std::size_t i = 1; i < entries_.size(); ++i)
    if (entries_[i].separation > entries_[far].separation) far = i;
  entries_[far] = {key, pair.separation};
  worst_ = 0;
  for (const Entry& x : entries_) worst_ = std::max(worst_, x.separation);
}

bool finish_contacts(std::vector<ContactPair>& pairs, std::size_t max_pairs) {
  // The pairs are sorted through light proxies that carry each pair's key,
  // computed once, at a fraction of the cost of moving whole pairs; the
  // sorts are stable, so the first found of a repeated pair stays.
  static thread_local std::vector<WideKey> keys;
  keys.clear();
  bool fits = true;
  for (const ContactPair& c : pairs) {
    keys.push_back(contact_key(c));
    for (int v : keys.back()) fits = fits && v >= -1 && v < 0xffff;
  }
  return fits ? finish_with<PackedKey>(keys, pairs, max_pairs, as_packed)
              : finish_with<WideKey>(keys, pairs, max_pairs, as_wide);
}

}  // namespace rrrt::geometry::cgal

#include "geometry/cgal/exact_proximity.h"

#include "geometry/cgal/contact_features.h"
#include "geometry/cgal/exact_collision.h"
#include "geometry/cgal/obb_distance.h"
#include "geometry/cgal/tree_walk.h"
#include "geometry/triangle_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rrrt::geometry::cgal {
namespace {

Eigen::Vector3d vec(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }
Point to_point(const Eigen::Vector3d& p) { return Point(p[0], p[1], p[2]); }

/// A shape's corners as a (possibly degenerate) triangle.
TriangleCorners corners_of(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::Triangle: return {vec(s.p[0]), vec(s.p[1]), vec(s.p[2])};
    case ShapeKind::Segment: return {vec(s.p[0]), vec(s.p[1]), vec(s.p[1])};
    case ShapeKind::Point: break;
  }
  return {vec(s.p[0]), vec(s.p[0]), vec(s.p[0])};
}

TrianglePair pair_of(const ExactScene& scene, std::int32_t rt, std::int32_t ot) {
  TrianglePair p;
  p.obstacle = scene.obstacles.obstacle[static_cast<std::size_t>(ot)];
  p.obstacle_triangle = scene.obstacles.local[static_cast<std::size_t>(ot)];
  p.robot_triangle = rt;
  return p;
}

/// A candidate separating plane of two triangles: normal to their closest
/// points' direction (computed as if they were disjoint; nothing here
/// relies on that), through the obstacle triangle's farthest corner along
/// it. gap[k] is robot corner k's distance in front of it, in double with a
/// relative 1e-9 and the culling margin (a bound on the projections'
/// rounding) taken off: where every gap is positive the plane separates the
/// triangles (they are disjoint). No plane when the closest points meet.
struct SeparatingPlane {
  bool valid = false;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  ///< unit, from the obstacle toward the robot
  std::array<double, 3> gap{};
  double distance = 0;  ///< of the closest points
  bool separates() const { return valid && gap[0] > 0 && gap[1] > 0 && gap[2] > 0; }
};

SeparatingPlane closest_points_plane(const TriangleCorners& rc, const TriangleCorners& oc, double margin,
                                     ClosestPoints* closest = nullptr) {
  SeparatingPlane out;
  const ClosestPoints c = closest_points_disjoint_triangles(rc, oc);
  if (closest != nullptr) *closest = c;
  out.distance = std::sqrt(c.squared_distance);
  if (!(out.distance > 0)) return out;
  out.valid = true;
  out.n = (c.p - c.q) / out.distance;
  double obstacle_side = -std::numeric_limits<double>::infinity();
  for (const auto& o : oc) obstacle_side = std::max(obstacle_side, out.n.dot(o));
  for (std::size_t k = 0; k < 3; ++k) out.gap[k] = (out.n.dot(rc[k]) - obstacle_side) * (1 - 1e-9) - margin;
  return out;
}

/// What every proximity walk reads: the scene, its proximity trees, the
/// posed robot and its boxes, and the culling margin at this pose.
struct ProximityWalk {
  const ExactScene& scene;
  const ProximityScene& prox;
  PosedRobot& robot;
  PosedProximityBoxes& boxes;
  double margin;
};

/// Shrinking-ball distance traits: nearer pairs first, prune by box distance.
struct DistanceTraits : ProximityWalk {
  static constexpr bool kOrdered = true;
  double best_sq;  // squared distance of the best pair so far (or of the cap)
  bool found = false;
  ClosestPoints best;
  std::int32_t best_r = -1, best_o = -1;
  double best_distance = std::sqrt(best_sq);  // kept with best_sq
  bool touching = false;                      // an intersecting pair was found (best_r, best_o)

  double priority(std::int32_t r, std::int32_t o) {
    return obb_distance_lower_bound(prox.obstacle_tree().node(o).box, boxes.box(r), margin, best_distance);
  }
  bool visit(std::int32_t, std::int32_t, double bound) { return bound * bound < best_sq; }
  bool leaf(std::int32_t rp, std::int32_t op) {
    const std::int32_t rt = prox.robot_triangle(rp);
    const std::int32_t ot = prox.obstacle_triangle(op);
    const Shape& rs = robot.shape(rt);
    const Shape& os = scene.obstacles.shapes[static_cast<std::size_t>(ot)];
    // Every intersecting pair reaches a leaf (its boxes' bound is 0, below
    // any positive best): the exact predicate decides collision here, for
    // every pair the closest points' plane does not prove apart.
    ClosestPoints c;
    const SeparatingPlane plane = closest_points_plane(corners_of(rs), corners_of(os), margin, &c);
    if (!plane.separates() && shapes_intersect(rs, os)) {
      touching = true;
      best_r = rt;
      best_o = ot;
      return true;
    }
    if (c.squared_distance < best_sq) {
      best_sq = c.squared_distance;
      best_distance = std::sqrt(best_sq);
      best = c;
      best_r = rt;
      best_o = ot;
      found = true;
    }
    return false;
  }
};

/// Collects the leaf pairs' feature pairs within eps, nearer box pairs
/// first. Once max_pairs distinct pairs are held, a box pair farther than
/// the farthest of them cannot add one of the max_pairs closest: it is
/// skipped (with a relative allowance, since separations and box bounds
/// round differently).
struct ContactTraits : ProximityWalk {
  static constexpr bool kOrdered = true;
  double eps;
  std::vector<ContactPair>& out;
  ClosestContacts closest;
  bool skipped = false;  // a box pair within eps was skipped for the cut-off

  double cutoff() const { return closest.full() ? std::min(eps, closest.worst() * (1 + 1e-7)) : eps; }
  double priority(std::int32_t r, std::int32_t o) {
    return obb_distance_lower_bound(prox.obstacle_tree().node(o).box, boxes.box(r), margin, cutoff());
  }
  bool visit(std::int32_t, std::int32_t, double bound) {
    if (bound > eps) return false;
    if (bound <= cutoff()) return true;
    skipped = true;
    return false;
  }
  bool leaf(std::int32_t rp, std::int32_t op) {
    const std::int32_t rt = prox.robot_triangle(rp);
    const auto ot = static_cast<std::size_t>(prox.obstacle_triangle(op));
    const auto& t = robot.robot().triangles[static_cast<std::size_t>(rt)];
    const FeatureSet rf = make_feature_set({robot.vertex(t[0]), robot.vertex(t[1]), robot.vertex(t[2])}, t);
    const auto& ids = scene.obstacles.corners[ot];
    const auto& v = scene.obstacles.vertices[static_cast<std::size_t>(scene.obstacles.obstacle[ot])];
    const FeatureSet of =
        make_feature_set({to_point(v[static_cast<std::size_t>(ids[0])]), to_point(v[static_cast<std::size_t>(ids[1])]),
                          to_point(v[static_cast<std::size_t>(ids[2])])},
                         ids);
    const std::size_t before = out.size();
    collect_contacts(rf, of, pair_of(scene, rt, static_cast<std::int32_t>(ot)), eps, out);
    for (std::size_t i = before; i < out.size(); ++i) closest.offer(out[i]);
    return false;
  }
};

/// The certification query: prunes box pairs that separating axes keep
/// apart under the request's motion, stops at the first triangle pair that
/// cannot be shown to stay apart (or intersects).
struct ClearanceTraits : ProximityWalk {
  static constexpr bool kOrdered = true;
  const ClearanceRequest& request;
  double reach = std::numeric_limits<double>::infinity();
  bool failed = false;
  bool collided = false;
  double failed_distance = 0;
  std::int32_t failed_r = -1, failed_o = -1;

  // Motion of a point at distance `arm` from the axis, less the sweep.
  double need(double arm) const { return request.translation + request.angular * arm; }
  // For every point of robot node r: on its body-frame box, |axis x p| is at
  // most |axis x centre| + sum_i half_i |axis x axis_i| (tight for boxes
  // along the axis, as tubes and rods turning about their length are).
  double arm_node(std::int32_t r) const {
    const Obb& b = prox.robot_tree().node(r).box;
    const double centre_arm = request.axis.cross(b.center).norm();
    double arm = centre_arm;
    for (int i = 0; i < 3; ++i) {
      const double c = request.axis.dot(b.axes.col(i));
      arm += b.half[i] * std::sqrt(std::max(0.0, 1 - c * c));
    }
    // Rounding of that sum: the box holds its points with a margin already.
    return std::min(arm * (1 + 1e-12), centre_arm + b.radius);
  }
  const Eigen::Vector3d axis_world = robot.map().m * request.axis;
  // How many times the window's motion a robot corner p (body frame) can
  // take before it crosses a plane it is `gap` in front of (unit normal n,
  // n_body in the body frame at the queried pose): the larger of the
  // isotropic bound and the coupled one of obb_motion_reach, here with the
  // corner's own n . (axis x p) and n . (axis x (axis x p)), the latter
  // one-sided (1 - cos >= 0).
  double corner_reach(double gap, const Eigen::Vector3d& n, const Eigen::Vector3d& n_body,
                      const Eigen::Vector3d& p) const {
    if (!(gap > 0)) return 0.0;
    const Eigen::Vector3d ap = request.axis.cross(p);
    const double arm = ap.norm();
    const double phi = request.angular;
    const double swept = n.dot(request.sweep);
    const double isotropic = (need(arm) + std::abs(swept)) * (1 + 1e-12);
    const double k = isotropic > 0 ? gap / isotropic : std::numeric_limits<double>::infinity();
    const double turn = n_body.dot(ap);
    const double slack = 1e-8 * (request.sweep.norm() + phi * arm);
    const double linear = (request.translation + std::abs(swept + phi * turn) + slack) * (1 + 1e-12);
    const double toward = std::max(0.0, -n_body.dot(request.axis.cross(ap))) + 1e-12 * arm;
    const double quadratic = 0.5 * phi * phi * toward * (1 + 1e-12);
    const double cubic = phi * phi * phi * (std::abs(turn) + 1e-12 * arm) / 6 * (1 + 1e-12);
    return std::max(k, scaled_motion_reach(gap, linear, quadratic, cubic, kCoupledCap));
  }
  // The motion of robot node r's box, kept for the next call: both children
  // of a split obstacle node are met with the same robot node.
  std::int32_t motion_node = -1;
  BoxMotion motion{};
  const BoxMotion& box_motion(std::int32_t r, const Obb& box) {
    if (r == motion_node) return motion;
    motion_node = r;
    motion.translation = request.translation;
    motion.phi = request.angular;
    motion.dirs.col(0) = request.sweep;
    if (motion.phi > 0) {  // a translation needs none of these
      motion.arm = arm_node(r);
      motion.dirs.col(1) = request.sweep + request.angular * axis_world.cross(box.center - robot.map().t);
      for (int i = 0; i < 3; ++i) motion.dirs.col(2 + i) = axis_world.cross(box.axes.col(i));
    }
    return motion;
  }
  // Beyond twice the motion the exact value matters little (the reach);
  // without a window nothing extends by it, and the first axis that proves
  // a pair apart ends its test (a plain tolerance query).
  const double reach_cap = request.window_half > 0 ? kBoxReachCap : 1.0;
  // Priority: how many times the motion the pair can take (riskiest first).
  double priority(std::int32_t r, std::int32_t o) {
    const Obb& box = boxes.box(r);
    return obb_motion_reach(prox.obstacle_tree().node(o).box, box, margin, box_motion(r, box), reach_cap);
  }
  std::vector<ClearanceFront::Entry>* cut = nullptr;  // where the walk stops, when kept
  // The parameter interval a pair's reach `ratio` proves (the window scaled
  // by it about its centre; rounding: a relative 1e-9 off).
  ClearanceFront::Entry proven(std::int32_t r, std::int32_t o, double ratio) const {
    const double c = request.window_centre;
    const double span = request.window_half > 0 ? request.window_half * ratio * (1 - 1e-9) : 0.0;
    return {r, o, c - span, c + span};
  }
  bool visit(std::int32_t r, std::int32_t o, double ratio) {
    if (!(ratio > 1)) {
      if (cut != nullptr && prox.robot_tree().node(r).leaf() && prox.obstacle_tree().node(o).leaf()) {
        // Narrowed by each of its triangle pairs (leaf()).
        leaf_entry = cut->size();
        cut->push_back(proven(r, o, std::numeric_limits<double>::infinity()));
      }
      return true;
    }
    reach = std::min(reach, ratio);
    if (cut != nullptr) cut->push_back(proven(r, o, ratio));
    return false;
  }
  std::size_t leaf_entry = 0;  // the cut's entry of the leaf pair being tested (its triangle pairs follow visit())
  void narrow_leaf_entry(double ratio) {
    if (cut == nullptr) return;
    ClearanceFront::Entry& entry = (*cut)[leaf_entry];
    const ClearanceFront::Entry e = proven(entry.robot_node, entry.obstacle_node, ratio);
    entry.from = std::max(entry.from, e.from);
    entry.until = std::min(entry.until, e.until);
  }
  bool leaf(std::int32_t rp, std::int32_t op) {
    const std::int32_t rt = prox.robot_triangle(rp);
    const std::int32_t ot = prox.obstacle_triangle(op);
    const auto& t = robot.robot().triangles[static_cast<std::size_t>(rt)];
    TriangleCorners rc;
    for (int k = 0; k < 3; ++k) rc[static_cast<std::size_t>(k)] = vec(robot.vertex(t[k]));
    const TriangleCorners oc = corners_of(scene.obstacles.shapes[static_cast<std::size_t>(ot)]);
    // The robot triangle stays on its side of the closest points' plane
    // while each corner moves less, along the normal, than its gap: then no
    // point of it meets the obstacle triangle (and they are disjoint now).
    const SeparatingPlane plane = closest_points_plane(rc, oc, margin);
    const double d = plane.distance;
    if (plane.valid) {
      const Eigen::Vector3d& n = plane.n;
      const Eigen::Vector3d n_body = robot.map().m.transpose() * n;
      double ratio = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& p = robot.robot().vertices[static_cast<std::size_t>(t[k])];
        ratio = std::min(ratio, corner_reach(plane.gap[static_cast<std::size_t>(k)], n, n_body, p));
      }
      if (ratio > 1) {
        reach = std::min(reach, ratio);
        narrow_leaf_entry(ratio);
        return false;
      }
    }
    // Short (or touching): the exact predicate tells which.
    const bool touching = shapes_intersect(robot.shape(rt), scene.obstacles.shapes[static_cast<std::size_t>(ot)]);
    return fail(rt, ot, touching ? 0.0 : d, touching);
  }
  bool fail(std::int32_t rt, std::int32_t ot, double d, bool touching) {
    failed = true;
    collided = touching;
    failed_distance = d;
    failed_r = rt;
    failed_o = ot;
    return true;
  }
};

/// The plain tolerance query (no window, no front): the same tests, each box
/// pair's when it is taken from the stack rather than when it is pushed, so
/// a query that stops at its first short pair skips the pairs it never
/// reaches.
struct UnorderedClearanceTraits : ClearanceTraits {
  static constexpr bool kOrdered = false;
  bool overlap(std::int32_t r, std::int32_t o) { return visit(r, o, priority(r, o)); }
};

}  // namespace

void exact_distance(const ExactScene& scene, const ProximityScene& prox, PosedRobot& robot, double margin,
                    const DistanceRequest& request, DistanceResult& result) {
  result = DistanceResult{};
  const double cap = request.upper_bound;
  PosedProximityBoxes boxes(prox.robot_tree(), robot.map());
  DistanceTraits traits{
      {scene, prox, robot, boxes, margin},
      cap < std::numeric_limits<double>::infinity() ? cap * cap : std::numeric_limits<double>::infinity(),
      false,
      ClosestPoints{},
      -1,
      -1};
  two_tree_walk(prox.robot_tree(), prox.obstacle_tree(), traits);
  if (traits.touching) {
    result.distance = 0;
    result.pair = pair_of(scene, traits.best_r, traits.best_o);
    const ClosestPoints c =
        closest_points_disjoint_triangles(corners_of(robot.shape(traits.best_r)),
                                          corners_of(scene.obstacles.shapes[static_cast<std::size_t>(traits.best_o)]));
    result.robot_point = c.p;
    result.obstacle_point = c.q;
    return;
  }
  // The surfaces do not meet; containment decides the rest.
  CollisionResult cres;
  exact_containment(scene, robot, margin, cres);
  if (cres.status == QueryStatus::Undecided) {
    result.status = QueryStatus::Undecided;
    result.distance = 0;  // an undecided containment test is never "free"
    return;
  }
  if (cres.in_collision) {
    result.distance = 0;
    result.pair.obstacle = cres.containing_obstacle;
    return;
  }
  if (!traits.found) {
    // Nothing closer than the cap (or no obstacle triangle at all).
    result.distance = cap;
    result.guarantee = Guarantee::LowerBound;
    return;
  }
  result.distance = std::sqrt(traits.best.squared_distance);
  if (!(result.distance > 0)) result.distance = std::numeric_limits<double>::denorm_min();
  result.robot_point = traits.best.p;
  result.obstacle_point = traits.best.q;
  result.pair = pair_of(scene, traits.best_r, traits.best_o);
}

void exact_contacts(const ExactScene& scene, const ProximityScene& prox, PosedRobot& robot, double margin,
                    const ContactRequest& request, ContactResult& result) {
  result = ContactResult{};
  if (!request.known_free) {
    CollisionRequest creq;
    CollisionResult cres;
    exact_collide(scene, robot, margin, creq, cres);
    result.in_collision = cres.in_collision || cres.status == QueryStatus::Undecided;
    result.status = cres.status;
  }
  const double eps = std::max(0.0, request.eps);
  PosedProximityBoxes boxes(prox.robot_tree(), robot.map());
  const std::size_t max_pairs = request.max_pairs;
  ContactTraits traits{{scene, prox, robot, boxes, margin}, eps, result.pairs, ClosestContacts(max_pairs)};
  two_tree_walk(prox.robot_tree(), prox.obstacle_tree(), traits);
  result.truncated = finish_contacts(result.pairs, max_pairs) || traits.skipped;
}

namespace {

// The answer of a finished clearance walk (pairs carried from a front cap
// the reach too).
void answer(const ExactScene& scene, const ClearanceTraits& walk, double carried_reach, ClearanceResult& result) {
  if (walk.failed) {
    result.in_collision = walk.collided;
    result.pair = pair_of(scene, walk.failed_r, walk.failed_o);
    result.pair_distance = walk.failed_distance;
    return;
  }
  result.clear = true;
  result.reach = std::max(1.0, std::min(walk.reach, carried_reach));
}

}  // namespace

void exact_clearance(const ExactScene& scene, const ProximityScene& prox, PosedRobot& robot, double margin,
                     const ClearanceRequest& request, ClearanceResult& result) {
  result = ClearanceResult{};
  PosedProximityBoxes boxes(prox.robot_tree(), robot.map());
  if (request.front == nullptr && !(request.window_half > 0)) {
    UnorderedClearanceTraits plain{{{scene, prox, robot, boxes, margin}, request}};
    two_tree_walk(prox.robot_tree(), prox.obstacle_tree(), plain);
    answer(scene, plain, std::numeric_limits<double>::infinity(), result);
    return;
  }
  ClearanceTraits traits{{scene, prox, robot, boxes, margin}, request};
  // The walk starts from the cut where the last query of this motion
  // stopped, and records its own. With a window, the old cut's pairs proven
  // apart over all of it are carried over untested.
  ClearanceFront* front = request.front;
  const bool reuse = front != nullptr && front->owner == &prox;
  const bool windowed = request.window_half > 0;
  const double lo = request.window_centre - request.window_half, hi = request.window_centre + request.window_half;
  std::vector<ClearanceFront::Entry> cut;
  std::vector<std::pair<std::int32_t, std::int32_t>> start;
  double carried_until = std::numeric_limits<double>::infinity();
  double carried_reach = std::numeric_limits<double>::infinity();
  if (reuse) {
    start.reserve(front->pairs.size());
    for (const ClearanceFront::Entry& e : front->pairs) {
      // Carried only when it also covers a next window as wide: a pair that
      // barely covers this one would cap the answer's reach, where testing
      // it again at this pose shows how far it really holds (carrying every
      // covering pair makes for more, narrower windows).
      if (windowed && e.from <= lo && e.until >= hi + (hi - lo)) {
        cut.push_back(e);
        carried_until = std::min(carried_until, e.until);
        carried_reach =
            std::min(carried_reach,
                     std::min(e.until - request.window_centre, request.window_centre - e.from) / request.window_half);
      } else {
        start.emplace_back(e.robot_node, e.obstacle_node);
      }
    }
  }
  if (front != nullptr) {
    cut.reserve(cut.size() + start.size() + 16);
    traits.cut = &cut;
  }
  // Every pair was carried: nothing to walk (an empty start means the roots).
  std::vector<std::pair<std::int32_t, std::int32_t>> unvisited;
  if (!reuse || !start.empty())
    two_tree_walk(prox.robot_tree(), prox.obstacle_tree(), traits, reuse ? &start : nullptr,
                  front != nullptr ? &unvisited : nullptr);
  if (front != nullptr) {
    if (traits.failed) {
      // A walk that fails part way still leaves a cut: the pairs it proved
      // apart (each claim holds alone), the failing leaf pair and the pairs
      // it had not reached, these two proving nothing. The next, narrower
      // window starts there instead of higher up (the first windows of a
      // motion often fall short, and would start from the roots again).
      const double c = request.window_centre;
      ClearanceFront::Entry& failing = cut[traits.leaf_entry];
      failing.from = failing.until = c;
      for (const auto& pair : unvisited) cut.push_back({pair.first, pair.second, c, c});
    }
    front->pairs.swap(cut);
    front->owner = &prox;
  }
  answer(scene, traits, carried_reach, result);
  if (result.clear && windowed) {
    result.until = std::min(carried_until, request.window_centre + request.window_half * traits.reach * (1 - 1e-9));
    result.until = std::max(result.until, hi);
  }
}

}  // namespace rrrt::geometry::cgal

#include "geometry/cgal/exact_proximity.h"

#include "geometry/cgal/contact_features.h"
#include "geometry/cgal/exact_collision.h"
#include "geometry/cgal/obb_distance.h"
#include "geometry/cgal/tree_walk.h"
#include "geometry/triangle_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrrt::geometry::cgal {
namespace {

Eigen::Vector3d vec(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }
Point to_point(const Eigen::Vector3d& p) { return Point(p[0], p[1], p[2]); }

/// Index in the combined obstacle soup of triangle `local` of obstacle `k`
/// (the soup keeps obstacles in order).
std::size_t combined_index(const ObstacleModel& obs, int k, int local) {
  const auto first = std::lower_bound(obs.obstacle.begin(), obs.obstacle.end(), k) - obs.obstacle.begin();
  return static_cast<std::size_t>(first) + static_cast<std::size_t>(local);
}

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

/// Shrinking-ball distance traits: best-first, prune by box distance.
struct DistanceTraits {
  static constexpr bool kOrdered = true;
  const ExactScene& scene;
  PosedRobot& robot;
  double margin;
  double best_sq;  // squared distance of the best pair so far (or the cap)
  bool found = false;
  ClosestPoints best;
  std::int32_t best_r = -1, best_o = -1;

  double bound(std::int32_t r, std::int32_t o) {
    return obb_distance_lower_bound(scene.obstacles.tree.node(o).box, robot.box(r), margin);
  }
  double priority(std::int32_t r, std::int32_t o) { return bound(r, o); }
  bool overlap(std::int32_t r, std::int32_t o) {
    const double b = bound(r, o);
    return b * b < best_sq;
  }
  bool leaf(std::int32_t rt, std::int32_t ot) {
    const ClosestPoints c = closest_points_disjoint_triangles(corners_of(robot.shape(rt)),
                                                              corners_of(scene.obstacles.shapes[static_cast<std::size_t>(ot)]));
    if (c.squared_distance < best_sq) {
      best_sq = c.squared_distance;
      best = c;
      best_r = rt;
      best_o = ot;
      found = true;
    }
    return false;
  }
};

/// Collects every leaf pair's feature pairs within eps.
struct ContactTraits {
  const ExactScene& scene;
  PosedRobot& robot;
  double margin;
  double eps;
  std::vector<ContactPair>& out;

  bool overlap(std::int32_t r, std::int32_t o) {
    return obb_distance_lower_bound(scene.obstacles.tree.node(o).box, robot.box(r), margin) <= eps;
  }
  bool leaf(std::int32_t rt, std::int32_t ot) {
    const auto& t = robot.robot().triangles[static_cast<std::size_t>(rt)];
    const FeatureSet rf = make_feature_set({robot.vertex(t[0]), robot.vertex(t[1]), robot.vertex(t[2])}, t);
    const auto o = static_cast<std::size_t>(ot);
    const auto& ids = scene.obstacles.corners[o];
    const auto& v = scene.obstacles.vertices[static_cast<std::size_t>(scene.obstacles.obstacle[o])];
    const FeatureSet of = make_feature_set({to_point(v[static_cast<std::size_t>(ids[0])]), to_point(v[static_cast<std::size_t>(ids[1])]),
                                            to_point(v[static_cast<std::size_t>(ids[2])])},
                                           ids);
    collect_contacts(rf, of, pair_of(scene, rt, ot), eps, out);
    return false;
  }
};

}  // namespace

void exact_distance(const ExactScene& scene, PosedRobot& robot, double margin, const DistanceRequest& request,
                    DistanceResult& result) {
  result = DistanceResult{};
  CollisionRequest creq;
  creq.first_hit_only = true;
  creq.max_pairs = 1;
  creq.containment = true;
  CollisionResult cres;
  exact_collide(scene, robot, margin, creq, cres);
  if (cres.status == QueryStatus::Undecided) {
    result.status = QueryStatus::Undecided;
    result.distance = 0;  // never "free" on an undecided containment test
    return;
  }
  if (cres.in_collision) {
    result.distance = 0;
    if (!cres.pairs.empty()) {
      const TrianglePair& p = cres.pairs.front();
      result.pair = p;
      const ClosestPoints c = closest_points_disjoint_triangles(
          corners_of(robot.shape(p.robot_triangle)),
          corners_of(scene.obstacles.shapes[combined_index(scene.obstacles, p.obstacle, p.obstacle_triangle)]));
      result.robot_point = c.p;
      result.obstacle_point = c.q;
    } else {
      result.pair.obstacle = cres.containing_obstacle;
    }
    return;
  }
  const double cap = request.upper_bound;
  DistanceTraits traits{scene, robot, margin, std::isfinite(cap) ? cap * cap : std::numeric_limits<double>::infinity()};
  two_tree_walk(scene.robot.tree, scene.obstacles.tree, traits);
  if (!traits.found) {
    // Nothing closer than the cap (or no obstacle triangle at all).
    result.distance = std::isfinite(cap) ? cap : std::numeric_limits<double>::infinity();
    result.guarantee = Guarantee::LowerBound;
    return;
  }
  result.distance = std::sqrt(traits.best.squared_distance);
  if (!(result.distance > 0)) result.distance = std::numeric_limits<double>::denorm_min();
  result.robot_point = traits.best.p;
  result.obstacle_point = traits.best.q;
  result.pair = pair_of(scene, traits.best_r, traits.best_o);
}

void exact_contacts(const ExactScene& scene, PosedRobot& robot, double margin, const ContactRequest& request,
                    ContactResult& result) {
  result = ContactResult{};
  CollisionRequest creq;
  CollisionResult cres;
  exact_collide(scene, robot, margin, creq, cres);
  result.in_collision = cres.in_collision || cres.status == QueryStatus::Undecided;
  result.status = cres.status;
  const double eps = std::max(0.0, request.eps);
  ContactTraits traits{scene, robot, margin, eps, result.pairs};
  two_tree_walk(scene.robot.tree, scene.obstacles.tree, traits);
  result.truncated = finish_contacts(result.pairs, request.max_pairs);
}

}  // namespace rrrt::geometry::cgal

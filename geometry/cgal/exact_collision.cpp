#include "geometry/cgal/exact_collision.h"

#include "geometry/cgal/obb_overlap.h"
#include "geometry/cgal/tree_walk.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rrrt::geometry::cgal {
namespace {

/// First-hit (or up to max_pairs) surface traits for two_tree_walk.
struct CollideTraits {
  const ExactScene& scene;
  PosedRobot& robot;
  double margin;
  std::size_t max_pairs;
  CollisionResult& result;

  bool overlap(std::int32_t r, std::int32_t o) {
    return !obb_disjoint(scene.obstacles.tree.node(o).box, robot.box(r), margin);
  }
  // rt, ot: group representatives; a hit stands for every member pair.
  bool leaf(std::int32_t rt, std::int32_t ot) {
    if (!shapes_intersect(robot.shape(rt), scene.obstacles.shapes[static_cast<std::size_t>(ot)])) return false;
    last_hit = {rt, ot};
    const ObstacleModel& obs = scene.obstacles;
    const DuplicateGroups& rd = robot.robot().duplicates;
    for (const std::int32_t* o = obs.duplicates.begin(ot); o != obs.duplicates.end(ot); ++o)
      for (const std::int32_t* r = rd.begin(rt); r != rd.end(rt); ++r) {
        TrianglePair pair;
        pair.obstacle = obs.obstacle[static_cast<std::size_t>(*o)];
        pair.obstacle_triangle = obs.local[static_cast<std::size_t>(*o)];
        pair.robot_triangle = *r;
        result.pairs.push_back(pair);
        if (result.pairs.size() >= max_pairs) return true;
      }
    return false;
  }
  std::array<std::int32_t, 2> last_hit{-1, -1};
};

// The hint's pairs, most recent first: the first that still intersects
// answers a first-hit query. Each test counts as a primitive test.
bool hit_recent(CollideTraits& traits, CollisionHint& hint) {
  const auto robot_triangles = static_cast<std::int32_t>(traits.robot.robot().triangles.size());
  const auto obstacle_shapes = static_cast<std::int32_t>(traits.scene.obstacles.shapes.size());
  for (std::size_t k = 0; k < hint.count; ++k) {
    const auto [rt, ot] = hint.pairs[k];
    if (rt < 0 || rt >= robot_triangles || ot < 0 || ot >= obstacle_shapes) continue;
    ++detail::walk_tests;
    if (!traits.leaf(rt, ot)) continue;
    std::rotate(hint.pairs.begin(), hint.pairs.begin() + static_cast<std::ptrdiff_t>(k),
                hint.pairs.begin() + static_cast<std::ptrdiff_t>(k) + 1);
    return true;
  }
  return false;
}

// A hit found by the walk becomes the hint's most recent pair.
void remember(CollisionHint& hint, const std::array<std::int32_t, 2>& pair) {
  if (pair[0] < 0) return;
  hint.count = std::min(hint.count + 1, CollisionHint::kCapacity);
  std::rotate(hint.pairs.begin(), hint.pairs.begin() + static_cast<std::ptrdiff_t>(hint.count) - 1,
              hint.pairs.begin() + static_cast<std::ptrdiff_t>(hint.count));
  hint.pairs[0] = pair;
}

// Ray directions for the winding count: six near-axis ones first (short
// exits from boxes), then diagonals. Generic (irrational-looking) offsets so
// axis-aligned meshes do not put edges exactly on a ray.
const std::array<Eigen::Vector3d, 14>& ray_directions() {
  static const std::array<Eigen::Vector3d, 14> dirs = [] {
    const double a = 0.0131357, b = 0.0217843;
    std::array<Eigen::Vector3d, 14> d = {Eigen::Vector3d(1, a, b),
                                         Eigen::Vector3d(-1, b, -a),
                                         Eigen::Vector3d(-b, 1, a),
                                         Eigen::Vector3d(a, -1, -b),
                                         Eigen::Vector3d(b, -a, 1),
                                         Eigen::Vector3d(-a, b, -1),
                                         Eigen::Vector3d(0.577, 0.5791, 0.5759),
                                         Eigen::Vector3d(-0.5803, 0.5762, 0.5749),
                                         Eigen::Vector3d(0.5747, -0.5788, 0.5771),
                                         Eigen::Vector3d(0.5768, 0.5741, -0.5806),
                                         Eigen::Vector3d(-0.5752, -0.5779, 0.5793),
                                         Eigen::Vector3d(-0.5786, 0.5757, -0.5761),
                                         Eigen::Vector3d(0.5795, -0.5744, -0.5778),
                                         Eigen::Vector3d(-0.5764, -0.5798, -0.5745)};
    for (auto& v : d) v.normalize();
    return d;
  }();
  return dirs;
}

// Distance along `dir` from `p` to the boundary of `box` (0 if outside).
double exit_length(const Obb& box, const Eigen::Vector3d& p, const Eigen::Vector3d& dir) {
  const Eigen::Vector3d tt = box.axes.transpose() * (p - box.center);
  const Eigen::Vector3d u = box.axes.transpose() * dir;
  double s = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (u[i] > 0) s = std::min(s, (box.half[i] - tt[i]) / u[i]);
    if (u[i] < 0) s = std::min(s, (-box.half[i] - tt[i]) / u[i]);
  }
  return std::isfinite(s) ? std::max(s, 0.0) : 0.0;
}

Eigen::Vector3d to_eigen(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

// Winding number of the surface elements selected by the walk about `p`,
// along rays that leave `bounds` (which holds every selected element).
// `walk(p, q, visit)` must call visit(shape, weight) for every selected
// element (nonzero winding weight) whose box the segment may meet; visit
// returns true to stop.
template <class Walk>
Inside winding_inside(const Point& p, const Obb& bounds, double margin, Walk&& walk) {
  const Eigen::Vector3d pe = to_eigen(p);
  if (point_outside_obb(pe, bounds, margin)) return Inside::No;
  const auto& dirs = ray_directions();
  std::array<std::pair<double, int>, 14> order;
  for (int i = 0; i < 14; ++i)
    order[static_cast<std::size_t>(i)] = {exit_length(bounds, pe, dirs[static_cast<std::size_t>(i)]), i};
  std::sort(order.begin(), order.end());
  for (const auto& [len, i] : order) {
    const Eigen::Vector3d& dir = dirs[static_cast<std::size_t>(i)];
    // q must be outside the bounds, where the winding number is 0.
    double reach = len + 0.01 * bounds.radius + 16 * margin + 1e-300;
    Eigen::Vector3d qe = pe + reach * dir;
    for (int grow = 0; grow < 8 && !point_outside_obb(qe, bounds, margin); ++grow) {
      reach *= 2;
      qe = pe + reach * dir;
    }
    if (!point_outside_obb(qe, bounds, margin) || qe == pe) continue;
    const Point q(qe[0], qe[1], qe[2]);
    int winding = 0;
    bool degenerate = false, on_surface = false;
    walk(pe, qe, [&](const Shape& s, int weight) {
      const Crossing c = segment_crossing(p, q, s);
      switch (c.kind) {
        case CrossingKind::None: return false;
        case CrossingKind::Proper: winding += weight * c.sign; return false;
        case CrossingKind::Degenerate: degenerate = true; return true;
        case CrossingKind::OnSurface: on_surface = true; return true;
      }
      return false;
    });
    if (on_surface) return Inside::Yes;
    if (!degenerate) return winding != 0 ? Inside::Yes : Inside::No;
  }
  return Inside::Undecided;
}

}  // namespace

Inside point_in_obstacle(const ExactScene& scene, std::int32_t k, const Point& p, double margin) {
  const ObstacleModel& obs = scene.obstacles;
  const auto& solid = obs.solids[static_cast<std::size_t>(k)];
  if (!solid.any_closed) return Inside::No;
  // Exact box test first: outside the exact bounds of the closed part means
  // outside every closed component.
  if (p.x() < solid.min.x() || p.y() < solid.min.y() || p.z() < solid.min.z() || p.x() > solid.max.x() ||
      p.y() > solid.max.y() || p.z() > solid.max.z())
    return Inside::No;
  Obb bounds;
  bounds.center = 0.5 * (solid.min + solid.max);
  bounds.half = 0.5 * (solid.max - solid.min) + Eigen::Vector3d::Constant(margin);
  bounds.radius = bounds.half.norm();
  return winding_inside(p, bounds, margin, [&](const Eigen::Vector3d& pe, const Eigen::Vector3d& qe, auto&& visit) {
    segment_walk(
        obs.tree, pe, qe, margin, [&](std::int32_t n) -> const Obb& { return obs.tree.node(n).box; },
        [&](std::int32_t f) {
          const auto i = static_cast<std::size_t>(f);
          if (obs.obstacle[i] != k || obs.winding_weight[i] == 0) return false;
          return visit(obs.shapes[i], obs.winding_weight[i]);
        });
  });
}

Inside point_in_robot(PosedRobot& robot, const Point& p, double margin) {
  const RobotModel& model = robot.robot();
  if (!model.any_closed) return Inside::No;
  const Obb& bounds = robot.box(0);
  return winding_inside(p, bounds, margin, [&](const Eigen::Vector3d& pe, const Eigen::Vector3d& qe, auto&& visit) {
    segment_walk(
        model.tree, pe, qe, margin, [&](std::int32_t n) -> const Obb& { return robot.box(n); },
        [&](std::int32_t f) {
          const int weight = model.winding_weight[static_cast<std::size_t>(f)];
          if (weight == 0) return false;
          return visit(robot.shape(f), weight);
        });
  });
}

void exact_collide(const ExactScene& scene, PosedRobot& robot, double margin, const CollisionRequest& request,
                   CollisionResult& result) {
  result.clear();
  result.guarantee = Guarantee::Exact;
  const std::size_t max_pairs = request.first_hit_only ? 1 : std::max<std::size_t>(1, request.max_pairs);
  CollideTraits traits{scene, robot, margin, max_pairs, result};
  CollisionHint* hint = max_pairs == 1 ? request.hint : nullptr;
  if (hint != nullptr && hint->scene != &scene) *hint = CollisionHint{&scene};
  if (hint == nullptr || !hit_recent(traits, *hint)) {
    two_tree_walk(robot.robot().tree, scene.obstacles.tree, traits);
    if (hint != nullptr) remember(*hint, traits.last_hit);
  }
  if (!result.pairs.empty()) {
    result.in_collision = true;
    return;
  }
  if (request.containment) exact_containment(scene, robot, margin, result);
}

void exact_containment(const ExactScene& scene, PosedRobot& robot, double margin, CollisionResult& result) {
  bool undecided = false;
  // The robot (each of its components) inside a closed obstacle.
  const RobotModel& model = robot.robot();
  for (std::size_t k = 0; k < scene.num_obstacles; ++k) {
    if (!scene.obstacles.solids[k].any_closed) continue;
    for (std::int32_t v : model.component_vertex) {
      const Inside in = point_in_obstacle(scene, static_cast<std::int32_t>(k), robot.vertex(v), margin);
      if (in == Inside::Yes) {
        result.in_collision = true;
        result.by_containment = true;
        result.containing_obstacle = static_cast<int>(k);
        return;
      }
      undecided = undecided || in == Inside::Undecided;
    }
  }
  // An obstacle (each of its components) inside the closed robot.
  if (model.any_closed) {
    const auto& points = scene.obstacles.component_point;
    for (std::size_t c = 0; c < points.size(); ++c) {
      const Inside in = point_in_robot(robot, points[c], margin);
      if (in == Inside::Yes) {
        result.in_collision = true;
        result.by_containment = true;
        result.robot_contains = true;
        result.containing_obstacle = scene.obstacles.component_obstacle[c];
        return;
      }
      undecided = undecided || in == Inside::Undecided;
    }
  }
  if (undecided) result.status = QueryStatus::Undecided;
}

}  // namespace rrrt::geometry::cgal

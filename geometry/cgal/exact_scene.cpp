#include "geometry/cgal/exact_scene.h"
#include "geometry/huge_pages.h"

#include "geometry/backend_input.h"
#include "geometry/cgal/obb_overlap.h"
#include "geometry/cgal/soup_topology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <string>
#include <thread>
#include <tuple>

namespace rrrt::geometry::cgal {
namespace {

// One triangle per leaf, as FCL: leaf tests are exact predicates and cost
// more than a box test, so tight leaves pay.
constexpr int kLeafSize = 1;

double max_abs(const TriangleMesh& mesh) {
  double s = 0;
  for (const auto& t : mesh.triangles)
    for (int v : t) s = std::max(s, mesh.vertices[static_cast<std::size_t>(v)].cwiseAbs().maxCoeff());
  return s;
}

Point to_point(const Eigen::Vector3d& p) { return Point(p[0], p[1], p[2]); }

// Per triangle: its group's representative, and +1 when its corners run in
// a rotation of the sorted order (-1 otherwise).
struct GroupOf {
  std::vector<std::int32_t> representative;
  std::vector<std::int8_t> parity;
};

// Groups triangles by (part, sorted corner coordinates).
DuplicateGroups group_duplicates(const std::vector<ObbTree::Corners>& corners, const std::vector<std::int32_t>& part,
                                 GroupOf& of) {
  const std::size_t n = corners.size();
  using Key = std::array<std::array<double, 3>, 3>;
  std::vector<Key> keys;
  reserve_huge(keys, n);
  keys.resize(n);
  std::vector<std::int8_t>& parity = of.parity;
  parity.assign(n, 1);
  for (std::size_t f = 0; f < n; ++f) {
    Key raw;
    for (int k = 0; k < 3; ++k) {
      const auto& p = corners[f][static_cast<std::size_t>(k)];
      raw[static_cast<std::size_t>(k)] = {p[0] + 0.0, p[1] + 0.0, p[2] + 0.0};  // -0 -> +0
    }
    keys[f] = raw;
    std::sort(keys[f].begin(), keys[f].end());
    const Key& k = keys[f];
    const bool even =
        (raw[0] == k[0] && raw[1] == k[1]) || (raw[0] == k[1] && raw[1] == k[2]) || (raw[0] == k[2] && raw[1] == k[0]);
    parity[f] = even ? 1 : -1;
  }
  std::vector<std::int32_t> idx(n);
  for (std::size_t f = 0; f < n; ++f) idx[f] = static_cast<std::int32_t>(f);
  auto key_less = [&](std::int32_t a, std::int32_t b) {
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    return std::tie(part[ua], keys[ua], a) < std::tie(part[ub], keys[ub], b);
  };
  std::sort(idx.begin(), idx.end(), key_less);
  std::vector<std::int32_t>& group_rep = of.representative;
  group_rep.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto f = static_cast<std::size_t>(idx[i]);
    const bool same = i > 0 && part[static_cast<std::size_t>(idx[i - 1])] == part[f] &&
                      keys[static_cast<std::size_t>(idx[i - 1])] == keys[f];
    group_rep[f] = same ? group_rep[static_cast<std::size_t>(idx[i - 1])] : idx[i];
  }
  DuplicateGroups g;
  std::vector<std::int32_t> count(n, 0);
  for (std::size_t f = 0; f < n; ++f) ++count[static_cast<std::size_t>(group_rep[f])];
  g.offset.assign(n + 1, 0);
  for (std::size_t f = 0; f < n; ++f) g.offset[f + 1] = g.offset[f] + count[f];
  g.members.resize(n);
  std::vector<std::int32_t> fill(g.offset.begin(), g.offset.end() - 1);
  for (std::size_t f = 0; f < n; ++f) {  // in triangle order: the representative comes first
    const auto r = static_cast<std::size_t>(group_rep[f]);
    g.members[static_cast<std::size_t>(fill[r]++)] = static_cast<std::int32_t>(f);
    if (r == f) g.representatives.push_back(static_cast<std::int32_t>(f));
  }
  return g;
}

// Moves the winding weights of each group onto its representative
// (sign-adjusted for its orientation).
void merge_weights(const GroupOf& of, std::vector<std::int8_t>& weights) {
  for (std::size_t f = 0; f < weights.size(); ++f) {
    const auto r = static_cast<std::size_t>(of.representative[f]);
    if (r == f) continue;
    // The representative may run the other way round: its crossings then
    // have the opposite sign.
    weights[r] = static_cast<std::int8_t>(weights[r] + weights[f] * of.parity[f] * of.parity[r]);
    weights[f] = 0;
  }
}

// Builds `tree` over the representatives only.
void build_tree(ObbTree& tree, const std::vector<ObbTree::Corners>& corners, const DuplicateGroups& groups) {
  tree.build_subset(corners, groups.representatives, kLeafSize, 0);
}

// Per combined triangle: its obstacle, index there, vertex indices and
// corner points.
void gather_obstacles(const Scene& scene, ObstacleModel& obs, std::vector<ObbTree::Corners>& corners) {
  std::size_t total = 0;
  for (const auto& mesh : scene.obstacles) total += mesh.triangles.size();
  reserve_huge(corners, total);
  reserve_huge(obs.obstacle, total);
  reserve_huge(obs.local, total);
  reserve_huge(obs.corners, total);
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    const TriangleMesh& mesh = scene.obstacles[k];
    obs.vertices.push_back(mesh.vertices);
    obs.scale = std::max(obs.scale, max_abs(mesh));
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      obs.obstacle.push_back(static_cast<std::int32_t>(k));
      obs.local.push_back(static_cast<std::int32_t>(f));
      obs.corners.push_back(mesh.triangles[f]);
      corners.push_back({mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2)});
    }
  }
}

// Per obstacle: its components, closed parts' bounds and winding weights;
// per combined triangle: its exact shape.
void analyze_obstacles(const Scene& scene, ObstacleModel& obs) {
  obs.solids.resize(scene.obstacles.size());
  std::vector<Shape> shapes;
  reserve_huge(shapes, obs.corners.size());
  obs.winding_weight.reserve(obs.corners.size());
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    const TriangleMesh& mesh = scene.obstacles[k];
    const SoupTopology topo = analyze_soup(mesh);
    for (std::size_t c = 0; c < topo.num_components(); ++c) {
      obs.component_point.push_back(to_point(mesh.vertices[static_cast<std::size_t>(topo.representative[c])]));
      obs.component_obstacle.push_back(static_cast<std::int32_t>(k));
    }
    auto& solid = obs.solids[k];
    const double inf = std::numeric_limits<double>::infinity();
    solid.min.setConstant(inf);
    solid.max.setConstant(-inf);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      shapes.push_back(
          classify_triangle(to_point(mesh.corner(f, 0)), to_point(mesh.corner(f, 1)), to_point(mesh.corner(f, 2))));
      obs.winding_weight.push_back(topo.winding_weight[f]);
      if (topo.closed[static_cast<std::size_t>(topo.component[f])] == 0) continue;
      solid.any_closed = true;
      for (int j = 0; j < 3; ++j) {
        solid.min = solid.min.cwiseMin(mesh.corner(f, j));
        solid.max = solid.max.cwiseMax(mesh.corner(f, j));
      }
    }
    if (!solid.any_closed) solid.min = solid.max = Eigen::Vector3d::Zero();
  }
  obs.shapes = SharedArray<Shape>(std::move(shapes));
}

}  // namespace

std::shared_ptr<const ExactScene> ExactScene::build(const Scene& scene) {
  auto out = std::make_shared<ExactScene>();
  check_backend_scene(scene);

  // Robot, body frame.
  RobotModel& robot = out->robot;
  robot.vertices = scene.robot.vertices;
  robot.triangles = scene.robot.triangles;
  robot.scale = max_abs(scene.robot);
  const SoupTopology rtopo = analyze_soup(scene.robot);
  robot.winding_weight = rtopo.winding_weight;
  robot.component_vertex = rtopo.representative;
  robot.any_closed = rtopo.any_closed();
  std::vector<ObbTree::Corners> corners;
  corners.reserve(robot.triangles.size());
  for (std::size_t f = 0; f < robot.triangles.size(); ++f)
    corners.push_back({scene.robot.corner(f, 0), scene.robot.corner(f, 1), scene.robot.corner(f, 2)});
  GroupOf robot_groups;
  robot.duplicates = group_duplicates(corners, std::vector<std::int32_t>(corners.size(), 0), robot_groups);
  merge_weights(robot_groups, robot.winding_weight);
  build_tree(robot.tree, corners, robot.duplicates);

  // Obstacles, world frame, as one soup. The tree (from the corners and
  // the groups alone) is built while the topology is analyzed.
  ObstacleModel& obs = out->obstacles;
  out->num_obstacles = scene.obstacles.size();
  corners.clear();
  gather_obstacles(scene, obs, corners);
  GroupOf groups;
  obs.duplicates = group_duplicates(corners, obs.obstacle, groups);
  std::exception_ptr tree_error;
  std::thread tree([&] {
    try {
      build_tree(obs.tree, corners, obs.duplicates);
    } catch (...) {
      tree_error = std::current_exception();
    }
  });
  try {
    analyze_obstacles(scene, obs);
  } catch (...) {
    tree.join();
    throw;
  }
  merge_weights(groups, obs.winding_weight);
  tree.join();
  if (tree_error) std::rethrow_exception(tree_error);
  return out;
}

double ExactScene::margin(const Eigen::Vector3d& t) const { return rounding_margin(obstacles.scale, robot.scale, t); }

PosedRobot::PosedRobot(const RobotModel& robot, const RigidMap& map) : robot_(robot), map_(map) {
  thread_local PoseScratch thread_scratch;
  if (!thread_scratch.busy) {
    s_ = &thread_scratch;
  } else {
    own_ = std::make_unique<PoseScratch>();  // nested query: do not clobber the outer one's cache
    s_ = own_.get();
  }
  s_->busy = true;
  const std::size_t nv = robot.vertices.size(), nn = robot.tree.nodes().size(), nf = robot.triangles.size();
  if (s_->vertex_stamp.size() < nv) {
    s_->vertex_stamp.resize(nv, 0);
    s_->vertex.resize(nv);
  }
  if (s_->box_stamp.size() < nn) {
    s_->box_stamp.resize(nn, 0);
    s_->box.resize(nn);
  }
  if (s_->shape_stamp.size() < nf) {
    s_->shape_stamp.resize(nf, 0);
    s_->shape.resize(nf);
  }
  if (++s_->generation == 0) {  // wrapped: old stamps could collide
    std::fill(s_->vertex_stamp.begin(), s_->vertex_stamp.end(), 0);
    std::fill(s_->box_stamp.begin(), s_->box_stamp.end(), 0);
    std::fill(s_->shape_stamp.begin(), s_->shape_stamp.end(), 0);
    s_->generation = 1;
  }
  gen_ = s_->generation;
}

PosedRobot::~PosedRobot() { s_->busy = false; }

const Obb& PosedRobot::box(std::int32_t n) {
  const auto i = static_cast<std::size_t>(n);
  if (s_->box_stamp[i] != gen_) {
    s_->box[i] = pose_box(robot_.tree.node(n).box, map_.m, map_.t);
    s_->box_stamp[i] = gen_;
  }
  return s_->box[i];
}

}  // namespace rrrt::geometry::cgal

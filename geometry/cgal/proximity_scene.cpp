#include "geometry/cgal/proximity_scene.h"

#include "geometry/cgal/obb_overlap.h"

#include <algorithm>
#include <array>
#include <set>

namespace rrrt::geometry::cgal {
namespace {

using Key = std::array<double, 9>;

/// The corners as a sorted set of positions (orientation and order ignored).
Key key_of(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  std::array<std::array<double, 3>, 3> p{{{a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}, {c.x(), c.y(), c.z()}}};
  std::sort(p.begin(), p.end());
  Key k;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      k[static_cast<std::size_t>(3 * i + j)] = p[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return k;
}

}  // namespace

std::shared_ptr<const ProximityScene> ProximityScene::build(const ExactScene& scene) {
  auto out = std::make_shared<ProximityScene>();
  // The robot is one mesh: its first copies are the exact tree's
  // representatives, whose primitives are already triangle indices.
  out->robot_tree_ = &scene.robot.tree;
  if (scene.num_obstacles <= 1) {
    out->obstacle_tree_ = &scene.obstacles.tree;
    return out;
  }
  // Several obstacle meshes: repeats across meshes are left out here, not in
  // the exact scene (which groups within one mesh only).
  const ObstacleModel& o = scene.obstacles;
  std::set<Key> seen;
  std::vector<ObbTree::Corners> corners;
  for (std::size_t f = 0; f < o.corners.size(); ++f) {
    const auto& v = o.vertices[static_cast<std::size_t>(o.obstacle[f])];
    const auto& t = o.corners[f];
    const ObbTree::Corners c{v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])],
                             v[static_cast<std::size_t>(t[2])]};
    if (!seen.insert(key_of(c[0], c[1], c[2])).second) continue;
    out->obstacle_triangle_.push_back(static_cast<std::int32_t>(f));
    corners.push_back(c);
  }
  out->own_obstacle_tree_.build(corners, 1);
  out->obstacle_tree_ = &out->own_obstacle_tree_;
  return out;
}

struct PosedProximityBoxes::Scratch {
  bool busy = false;
  std::uint32_t generation = 0;
  std::vector<std::uint32_t> stamp;
  std::vector<Obb> box;
};

PosedProximityBoxes::PosedProximityBoxes(const ObbTree& tree, const RigidMap& map) : tree_(tree), map_(map) {
  thread_local Scratch thread_scratch;
  if (!thread_scratch.busy) {
    s_ = &thread_scratch;
  } else {
    own_ = std::make_unique<Scratch>();
    s_ = own_.get();
  }
  s_->busy = true;
  const std::size_t n = tree.nodes().size();
  if (s_->stamp.size() < n) {
    s_->stamp.resize(n, 0);
    s_->box.resize(n);
  }
  if (++s_->generation == 0) {
    std::fill(s_->stamp.begin(), s_->stamp.end(), 0);
    s_->generation = 1;
  }
  gen_ = s_->generation;
}

PosedProximityBoxes::~PosedProximityBoxes() { s_->busy = false; }

const Obb& PosedProximityBoxes::box(std::int32_t n) {
  const auto i = static_cast<std::size_t>(n);
  if (s_->stamp[i] != gen_) {
    s_->box[i] = pose_box(tree_.node(n).box, map_.m, map_.t);
    s_->stamp[i] = gen_;
  }
  return s_->box[i];
}

}  // namespace rrrt::geometry::cgal

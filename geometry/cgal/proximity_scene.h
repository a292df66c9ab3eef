#pragma once
// Trees for the distance and contact queries: the exact scene's soups with
// repeated triangles left out.
//
// Internal to geometry/cgal/ (Eigen only). Distance and contacts are
// properties of point sets, and soups repeat triangles a lot (exporters
// write double-sided faces as two copies; all of OMPL.app's meshes do), so
// these trees hold one triangle per distinct point set: half the leaves on
// each side, a quarter of the leaf pairs. The collision query keeps the
// exact scene's own trees. The trees are the exact backend's ObbTree, walked
// by the same two_tree_walk.
#include "geometry/cgal/exact_scene.h"
#include "geometry/cgal/obb_tree.h"
#include "geometry/cgal/rigid_map.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace rrrt::geometry::cgal {

class ProximityScene {
 public:
  const ObbTree& robot_tree() const { return *robot_tree_; }        ///< body frame
  const ObbTree& obstacle_tree() const { return *obstacle_tree_; }  ///< world frame
  /// The robot triangle of robot_tree()'s primitive `p` (the exact tree's
  /// primitives are triangle indices).
  std::int32_t robot_triangle(std::int32_t p) const { return p; }
  /// The combined obstacle triangle of obstacle_tree()'s primitive `p`.
  std::int32_t obstacle_triangle(std::int32_t p) const {
    return obstacle_triangle_.empty() ? p : obstacle_triangle_[static_cast<std::size_t>(p)];
  }

  /// Builds both trees from `scene` (which must outlive the result). A
  /// repeated triangle is one whose three corner positions, as a set, equal
  /// an earlier triangle's (orientation and corner order ignored); the first
  /// copy is kept. Within one mesh that is exactly the exact scene's
  /// duplicate grouping (same point sets, first copy as representative), so
  /// the robot's tree, and the obstacles' when there is one obstacle mesh,
  /// are the exact scene's own trees (the same boxes a separate build would
  /// give), shared instead of built again.
  static std::shared_ptr<const ProximityScene> build(const ExactScene& scene);

 private:
  ObbTree own_obstacle_tree_;
  const ObbTree* robot_tree_ = nullptr;
  const ObbTree* obstacle_tree_ = nullptr;
  std::vector<std::int32_t> obstacle_triangle_;  ///< empty when the exact scene's tree is shared (identity)
};

/// World-frame boxes of ProximityScene::robot_tree's nodes at one pose,
/// posed lazily and cached for the query (thread-local scratch, as
/// PosedRobot does; not shareable between threads).
class PosedProximityBoxes {
 public:
  PosedProximityBoxes(const ObbTree& tree, const RigidMap& map);
  ~PosedProximityBoxes();
  PosedProximityBoxes(const PosedProximityBoxes&) = delete;
  PosedProximityBoxes& operator=(const PosedProximityBoxes&) = delete;
  const Obb& box(std::int32_t n);

 private:
  struct Scratch;
  const ObbTree& tree_;
  const RigidMap& map_;
  Scratch* s_ = nullptr;
  std::unique_ptr<Scratch> own_;
  std::uint32_t gen_ = 0;
};

}  // namespace rrrt::geometry::cgal

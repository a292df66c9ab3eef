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

struct ProximityScene {
  ObbTree robot_tree;                        ///< body frame; primitive p is robot triangle robot_triangle[p]
  std::vector<std::int32_t> robot_triangle;  ///< the first copy of each distinct robot point set
  ObbTree obstacle_tree;  ///< world frame; primitive p is combined obstacle triangle obstacle_triangle[p]
  std::vector<std::int32_t> obstacle_triangle;

  /// Builds both trees from `scene` (and the meshes it was built from, for
  /// the robot's body-frame corners). A repeated triangle is one whose three
  /// corner positions, as a set, equal an earlier triangle's (orientation and
  /// corner order ignored); the first copy is kept.
  static std::shared_ptr<const ProximityScene> build(const ExactScene& scene);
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

#pragma once
// The exact backend's prepared scene and the per-query posed robot.
//
// Internal to geometry/cgal/ (includes CGAL). ExactScene is built once from
// a Scene: an OBB tree over the robot (body frame), one over all obstacle
// triangles together (world frame), exact shapes for the obstacle
// triangles, and the topology needed for containment. PosedRobot is the
// robot at one query pose: vertices, node boxes and triangle shapes are
// posed lazily, only where a traversal reaches them, and cached for the rest
// of the query. Every query kind (collision here; distance and contacts)
// reads posed robot coordinates only through PosedRobot, so they all see
// the same doubles.
#include "geometry/cgal/cgal_types.h"
#include "geometry/cgal/exact_shapes.h"
#include "geometry/cgal/obb_tree.h"
#include "geometry/cgal/rigid_map.h"
#include "geometry/cgal/shared_array.h"
#include "geometry/scene.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace rrrt::geometry::cgal {

/// Triangles with the same corner coordinates (as a sorted triple, within
/// one mesh) form a group: the trees hold one representative per group, and
/// a hit on it stands for every member (same point set, same exact answer).
/// Double-sided soups (every triangle twice, as in OMPL.app's meshes) so
/// cost no more than single-sided ones.
struct DuplicateGroups {
  /// Per triangle t: when t represents a group, its members (t first) are
  /// members[offset[t] .. offset[t + 1]); empty for the other members.
  std::vector<std::int32_t> offset;
  std::vector<std::int32_t> members;
  std::vector<std::int32_t> representatives;  ///< one per group, in triangle order
  const std::int32_t* begin(std::int32_t rep) const { return members.data() + offset[static_cast<std::size_t>(rep)]; }
  const std::int32_t* end(std::int32_t rep) const { return members.data() + offset[static_cast<std::size_t>(rep) + 1]; }
};

/// The robot in its body frame.
struct RobotModel {
  std::vector<Eigen::Vector3d> vertices;      ///< body frame, as in the Scene
  std::vector<std::array<int, 3>> triangles;  ///< as in the Scene
  /// Per triangle, see SoupTopology, summed onto each group's
  /// representative (the only triangle the winding walk sees).
  std::vector<std::int8_t> winding_weight;
  DuplicateGroups duplicates;
  std::vector<std::int32_t> component_vertex;  ///< one vertex index per connected component
  bool any_closed = false;
  ObbTree tree;      ///< primitives are the representative triangles' indices
  double scale = 0;  ///< largest absolute body coordinate
};

/// All obstacles, world frame, as one soup with back-references.
struct ObstacleModel {
  SharedArray<Shape> shapes;                           ///< per combined triangle, classified once
  std::vector<std::int32_t> obstacle;                  ///< per combined triangle: index into Scene::obstacles
  std::vector<std::int32_t> local;                     ///< per combined triangle: index in that obstacle mesh
  std::vector<std::array<int, 3>> corners;             ///< per combined triangle: vertex indices in that obstacle mesh
  std::vector<std::vector<Eigen::Vector3d>> vertices;  ///< per obstacle: its vertex list (world frame)
  /// Per combined triangle, see SoupTopology (per obstacle), summed onto
  /// each group's representative.
  std::vector<std::int8_t> winding_weight;
  DuplicateGroups duplicates;  ///< over combined triangles, never across obstacles
  ObbTree tree;                ///< primitives are the representative combined triangles' indices
  double scale = 0;

  /// Per obstacle: whether it has closed components, and their exact
  /// bounding box (a point outside it is outside every closed component).
  struct Solid {
    bool any_closed = false;
    Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
  };
  std::vector<Solid> solids;
  /// One vertex per connected component of every obstacle, with its obstacle.
  std::vector<Point> component_point;
  std::vector<std::int32_t> component_obstacle;
};

/// The prepared scene. Immutable after build; shared by all queries.
struct ExactScene {
  RobotModel robot;
  ObstacleModel obstacles;
  std::size_t num_obstacles = 0;

  /// Validates and prepares `scene`. Throws InputError (naming the mesh) for
  /// an empty robot, an index out of range or a non-finite coordinate.
  static std::shared_ptr<const ExactScene> build(const Scene& scene);

  /// Rounding margin for culling at translation `t` (see rounding_margin()).
  double margin(const Eigen::Vector3d& t) const;
};

/// Scratch memory for one query (stamped caches, reused across queries by
/// each thread; see PosedRobot).
struct PoseScratch {
  std::uint32_t generation = 0;
  bool busy = false;
  std::vector<std::uint32_t> vertex_stamp, box_stamp, shape_stamp;
  std::vector<Point> vertex;
  std::vector<Obb> box;
  std::vector<Shape> shape;
};

/// The robot at one pose, posed lazily. Not shareable between threads: make
/// one per query. It borrows this thread's scratch (or its own when the
/// thread's is in use by an enclosing query), so construction is cheap.
class PosedRobot {
 public:
  PosedRobot(const RobotModel& robot, const RigidMap& map);
  ~PosedRobot();
  PosedRobot(const PosedRobot&) = delete;
  PosedRobot& operator=(const PosedRobot&) = delete;

  const RigidMap& map() const { return map_; }
  const RobotModel& robot() const { return robot_; }

  /// World coordinates of robot vertex `v`: RigidMap::apply, once per query.
  const Point& vertex(int v) {
    const auto i = static_cast<std::size_t>(v);
    if (s_->vertex_stamp[i] != gen_) {
      const Eigen::Vector3d w = map_.apply(robot_.vertices[i]);
      s_->vertex[i] = Point(w[0], w[1], w[2]);
      s_->vertex_stamp[i] = gen_;
    }
    return s_->vertex[i];
  }

  /// World-frame box of robot tree node `n`.
  const Obb& box(std::int32_t n);

  /// Exact shape of robot triangle `f` at this pose (classified on the posed
  /// coordinates: posing can make a sliver degenerate or the reverse).
  const Shape& shape(std::int32_t f) {
    const auto i = static_cast<std::size_t>(f);
    if (s_->shape_stamp[i] != gen_) {
      const auto& t = robot_.triangles[i];
      s_->shape[i] = classify_triangle(vertex(t[0]), vertex(t[1]), vertex(t[2]));
      s_->shape_stamp[i] = gen_;
    }
    return s_->shape[i];
  }

 private:
  const RobotModel& robot_;
  RigidMap map_;
  PoseScratch* s_ = nullptr;
  std::unique_ptr<PoseScratch> own_;
  std::uint32_t gen_ = 0;
};

}  // namespace rrrt::geometry::cgal

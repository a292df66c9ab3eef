#pragma once
// A bounding-volume hierarchy of oriented boxes over a triangle soup.
//
// Internal to geometry/cgal/ (Eigen only, no CGAL): the exact backend builds
// one tree over the robot (body frame) and one over all obstacles (world
// frame) and walks them together (two_tree_walk.h). Boxes only cull; the
// exact predicates at the leaves decide. Culling is conservative: every box
// contains its triangles' vertices with a rounding margin (see ObbTree::build).
#include "geometry/cgal/shared_array.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace rrrt::geometry::cgal {

/// An oriented box: points x with |axes.col(i) . (x - center)| <= half[i].
/// The axes are orthonormal (to rounding) and right-handed.
struct Obb {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< columns are the box axes
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  ///< half extents along the axes
  double radius = 0;                               ///< |half|: radius of the circumscribed ball, also the descent size
};

/// One node. Internal nodes have two children at `child` and `child + 1`;
/// leaves hold `count` primitives starting at `first` in ObbTree::order().
struct ObbNode {
  Obb box;
  std::int32_t child = -1;  ///< first child, or -1 for a leaf
  std::int32_t first = 0;   ///< leaves: first primitive slot in order()
  std::int32_t count = 0;   ///< leaves: number of primitives
  bool leaf() const { return child < 0; }
};

/// An OBB tree over triangles given by their corner points.
class ObbTree {
 public:
  using Corners = std::array<Eigen::Vector3d, 3>;

  /// Builds the tree top-down over `triangles` (corner points in the frame of
  /// the mesh). Each node's box axes are the principal axes of its corners
  /// (or the coordinate axes when that box is smaller); nodes split at the
  /// mean of the triangle centroids along the box's longest axis (at the
  /// median when the mean does not separate them), down to `leaf_size`
  /// triangles per leaf. `margin` (>= 0, scene units) is added to every half
  /// extent, on top of a rounding bound computed here, so that the stored box
  /// provably contains the corners despite rounding in the fit.
  /// `ids` (optional, same size as `triangles`): the primitive id stored for
  /// each input triangle (default: its position in `triangles`).
  /// An empty input gives an empty tree (no nodes).
  void build(const std::vector<Corners>& triangles, int leaf_size = 1, double margin = 0,
             const std::vector<std::int32_t>* ids = nullptr);
  /// The same tree as build() over the triangles triangles[subset[i]] with
  /// ids = subset, without copying them.
  void build_subset(const std::vector<Corners>& triangles, std::vector<std::int32_t> subset, int leaf_size = 1,
                    double margin = 0);

  /// A tree as build() made it, from its parts (the scene cache's mapped copy).
  void restore(SharedArray<ObbNode> nodes, SharedArray<std::int32_t> order, double scale) {
    nodes_ = std::move(nodes);
    order_ = std::move(order);
    scale_ = scale;
  }

  bool empty() const { return nodes_.empty(); }
  const SharedArray<ObbNode>& nodes() const { return nodes_; }
  const ObbNode& node(std::int32_t i) const { return nodes_[static_cast<std::size_t>(i)]; }
  /// Primitive (triangle) index stored in leaf slot `slot`.
  std::int32_t primitive(std::int32_t slot) const { return order_[static_cast<std::size_t>(slot)]; }
  const SharedArray<std::int32_t>& order() const { return order_; }
  /// Largest absolute coordinate among all corners (for rounding bounds).
  double coordinate_scale() const { return scale_; }

 private:
  struct BuildInput {
    const std::vector<Corners>* triangles;
    const std::vector<Eigen::Vector3d>* centroid;
    int leaf_size;
    double margin;
  };
  struct Task {
    std::int32_t node, begin, end;
  };
  void build_over(const std::vector<Corners>& triangles, std::vector<std::int32_t> slots, int leaf_size, double margin,
                  const std::vector<std::int32_t>* ids);
  /// Fits task.node's box; for an internal node, partitions its slots and
  /// sets `split` (the first slot of the second child), else -1.
  void fit_node(const BuildInput& in, const Task& task, std::int32_t& split);
  /// Builds the subtree of `root`, its children's nodes from `next_free` on.
  void build_subtree(const BuildInput& in, Task root, std::int32_t next_free);
  /// Renumbers the nodes in the order a single-threaded build numbers them.
  void number_in_build_order();

  std::vector<ObbNode> building_;  ///< the nodes while build() runs
  std::vector<std::int32_t> building_order_;
  SharedArray<ObbNode> nodes_;
  SharedArray<std::int32_t> order_;
  double scale_ = 0;
};

/// Fits a box to points: principal axes of their covariance, or the
/// coordinate axes when that box has less volume (plus a tie-break on
/// surface). Half extents are inflated by a rounding bound relative to
/// `scale` (the largest absolute coordinate) plus `margin`.
Obb fit_obb(const std::vector<Eigen::Vector3d>& points, double scale, double margin);

}  // namespace rrrt::geometry::cgal

#pragma once
// Exact DISP nearest neighbours through kd-trees over anchor points.
#include "planning/nearest/nearest_neighbors.h"

#include <array>

namespace rrrt::planning {

/// Exact nearest-neighbour search under DISP with sublinear average cost.
///
/// A few anchors p_1..p_K, hull vertices spread over the robot's hull
/// (DispMetric::anchors), give each pose q the 3K-vector of their world
/// positions A(q) = (q(p_1), ..., q(p_K)). Since DISP is the maximum
/// displacement over all hull vertices,
///   L(a, b) = max_k |a(p_k) - b(p_k)| <= DISP(a, b)
/// (equality for pure translations). Poses are indexed by kd-trees over A
/// (splitting the widest coordinate of each node's tight bounding box at the
/// median). A query walks nodes best first by the box version of L (per
/// anchor, the distance from q(p_k) to the box's 3-D slice; the maximum over
/// anchors bounds L, hence DISP, for every pose inside), evaluates L for each
/// pose of a leaf (3K coordinates, leaving at the first anchor that is too
/// far), and evaluates the exact DISP (DispMetric::distance_capped) only for
/// poses whose bound does not exceed the current answer. It stops when the
/// smallest remaining bound exceeds the answer. Only poses whose DISP is
/// provably larger are ever discarded, so the answer equals brute force,
/// tie order (distance, then id) included.
///
/// Rounding: a bound discards only when it exceeds the current answer by
/// more than 1e-12 times the coordinates' magnitude (plus 1e-12 relative),
/// far above the rounding of either side; the margin costs a few extra exact
/// evaluations, never a wrong answer.
///
/// Growth (points are added one at a time as a planner's tree grows): the
/// logarithmic method. New points go to a small unindexed buffer; when it
/// fills, it is merged with the trees of sizes 1, 2, 4, ... times the buffer
/// size into one new balanced tree (like a binary counter), so every tree is
/// balanced, insertion is amortized O(log^2 n) and a query searches O(log n)
/// trees with one shared bound. No insertion order can unbalance it.
class DispKdTree : public NearestNeighbors {
 public:
  /// Anchors used by default (12 coordinates per pose).
  static constexpr std::size_t kDefaultAnchors = 4;
  /// `anchors`: how many hull vertices to index, 1..8 (fewer if the hull has
  /// fewer vertices).
  explicit DispKdTree(std::shared_ptr<const geometry::DispMetric> metric, std::size_t anchors = kDefaultAnchors);
  std::string name() const override { return "kdtree"; }
  void add(const geometry::Pose& q) override;
  std::size_t size() const override { return poses_.size(); }
  void clear() override;
  const geometry::Pose& pose(std::size_t id) const override { return poses_.at(id); }
  Neighbor nearest(const geometry::Pose& q) const override;
  std::vector<Neighbor> k_nearest(const geometry::Pose& q, std::size_t k) const override;
  std::vector<Neighbor> within_radius(const geometry::Pose& q, double radius) const override;
  std::size_t memory_bytes() const override;

  /// Points per leaf and in the unindexed buffer.
  static constexpr std::size_t kLeafSize = 32;
  static constexpr std::size_t kBufferSize = 32;
  static constexpr std::size_t kMaxAnchors = 8;

 private:
  struct Node {
    std::uint32_t begin = 0, end = 0;    // range in Tree::ids
    std::int32_t left = -1, right = -1;  // children (-1: leaf)
  };
  struct Tree {
    std::vector<std::uint32_t> ids;
    std::vector<Node> nodes;     // nodes[0] is the root
    std::vector<double> boxes;   // per node: dim lows, then dim highs
    std::vector<double> coords;  // dim per entry of ids, in ids order (leaves scan memory in order)
    bool empty() const { return ids.empty(); }
  };
  class Search;  // one query's state: anchor positions and the discard rule

  void build(Tree& tree, std::vector<std::uint32_t> ids) const;
  std::int32_t build_node(Tree& tree, std::uint32_t begin, std::uint32_t end) const;
  const double* coords(std::size_t id) const { return &coords_[id * dim_]; }
  void anchor_coords(const geometry::Pose& q, double* out) const;
  template <class Visit>
  void search(const geometry::Pose& q, Visit& visit) const;

  std::shared_ptr<const geometry::DispMetric> metric_;
  std::vector<Eigen::Vector3d> anchors_;  // body frame
  std::size_t dim_ = 0;                   // 3 * anchors
  std::vector<geometry::Pose> poses_;
  std::vector<double> coords_;  // dim_ per pose: the anchors' world positions
  std::vector<std::uint32_t> buffer_;
  std::vector<Tree> trees_;  // trees_[i] holds 0 or kBufferSize * 2^i points
  double scale_ = 0;         // max |coordinate| stored (rounding margin)
};

}  // namespace rrrt::planning

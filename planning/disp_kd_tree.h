#pragma once
// Exact DISP nearest neighbours through a Euclidean embedding and kd-trees.
#include "planning/nearest_neighbors.h"

#include <array>

namespace rrrt::planning {

/// Exact nearest-neighbour search under DISP with sublinear average cost.
///
/// Each pose q is stored with its 12-D embedding phi(q) (DispMetric::embed),
/// whose Euclidean distances are lower bounds of DISP:
///   |phi(a) - phi(b)| <= DISP(a, b) <= ~2 |phi(a) - phi(b)|.
/// Points are indexed by kd-trees over phi (splitting the widest coordinate of
/// each node's tight bounding box at the median). A query walks the nodes
/// best first by their box distance to phi(q) (a lower bound of DISP to every
/// pose inside), checks each stored pose's embedded distance (another lower
/// bound, 12 flops), and evaluates the exact DISP only for poses whose lower
/// bound does not exceed the current answer. It stops when the smallest
/// remaining lower bound exceeds the answer. Since it only ever discards poses
/// whose DISP is provably larger, the answer equals brute force, including
/// the tie order (distance, then id).
///
/// Rounding: a lower bound discards only when it exceeds the current answer by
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
  explicit DispKdTree(std::shared_ptr<const geometry::DispMetric> metric);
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
  static constexpr std::size_t kLeafSize = 8;
  static constexpr std::size_t kBufferSize = 32;

 private:
  static constexpr int kDim = 12;
  struct Node {
    std::uint32_t begin = 0, end = 0;   // range in Tree::ids
    std::int32_t left = -1, right = -1;  // children (-1: leaf)
    std::array<double, kDim> lo{}, hi{};  // tight box of the embedded points
  };
  struct Tree {
    std::vector<std::uint32_t> ids;
    std::vector<Node> nodes;  // nodes[0] is the root
    bool empty() const { return ids.empty(); }
  };
  class Search;  // one query's state (the shared bound and the rule that discards)

  void build(Tree& tree, std::vector<std::uint32_t> ids) const;
  std::int32_t build_node(Tree& tree, std::uint32_t begin, std::uint32_t end) const;
  const double* emb(std::size_t id) const { return &embeddings_[id * kDim]; }
  template <class Visit>
  void search(const geometry::Pose& q, Search& s, Visit&& visit) const;

  std::shared_ptr<const geometry::DispMetric> metric_;
  std::vector<geometry::Pose> poses_;
  std::vector<double> embeddings_;  // kDim per pose
  std::vector<std::uint32_t> buffer_;
  std::vector<Tree> trees_;  // trees_[i] holds 0 or kBufferSize * 2^i points
  double scale_ = 0;         // max |embedding coordinate| stored (rounding margin)
};

}  // namespace rrrt::planning

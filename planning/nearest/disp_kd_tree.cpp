#include "planning/nearest/disp_kd_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <vector>

namespace rrrt::planning {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative margin on lower bounds (see the class comment on rounding).
constexpr double kRel = 1e-12;

}  // namespace

/// One query: the anchors' positions at q and the discard rule, in squared
/// distances (no square roots in the walk).
class DispKdTree::Search {
 public:
  Search(const DispKdTree& tree, const geometry::Pose& q) : dim_(tree.dim_) {
    tree.anchor_coords(q, x_.data());
    double m = tree.scale_;
    for (std::size_t k = 0; k < dim_; ++k) m = std::max(m, std::abs(x_[k]));
    abs_margin_ = kRel * m;
  }
  /// Squared bound above which a squared lower bound proves DISP > bound:
  /// lb (1 - rel) - abs > bound.
  double threshold(double bound) const {
    if (std::isinf(bound)) return kInf;
    const double t = (bound + abs_margin_) / (1 - kRel);
    return t * t;
  }
  /// max over anchors of the squared distance to stored coordinates p; stops
  /// (returning a value > limit) at the first anchor beyond `limit`.
  double point_bound(const double* p, double limit) const {
    double worst = 0;
    for (std::size_t k = 0; k < dim_; k += 3) {
      const double dx = p[k] - x_[k], dy = p[k + 1] - x_[k + 1], dz = p[k + 2] - x_[k + 2];
      const double d = dx * dx + dy * dy + dz * dz;
      if (d > limit) return d;
      worst = std::max(worst, d);
    }
    return worst;
  }
  /// max over anchors of the squared distance to the box's 3-D slice.
  double box_bound(const double* lo, const double* hi) const {
    double worst = 0;
    for (std::size_t k = 0; k < dim_; k += 3) {
      double d = 0;
      for (std::size_t j = k; j < k + 3; ++j) {
        const double o = x_[j] < lo[j] ? lo[j] - x_[j] : (x_[j] > hi[j] ? x_[j] - hi[j] : 0.0);
        d += o * o;
      }
      worst = std::max(worst, d);
    }
    return worst;
  }

 private:
  std::size_t dim_;
  std::array<double, 3 * kMaxAnchors> x_{};
  double abs_margin_ = 0;
};

DispKdTree::DispKdTree(std::shared_ptr<const geometry::DispMetric> metric, std::size_t anchors)
    : metric_(std::move(metric)) {
  if (!metric_) throw std::logic_error("DispKdTree: no metric");
  if (anchors < 1 || anchors > kMaxAnchors) throw std::logic_error("DispKdTree: anchors must be 1..8");
  anchors_ = metric_->anchors(anchors);
  dim_ = 3 * anchors_.size();
}

void DispKdTree::anchor_coords(const geometry::Pose& q, double* out) const {
  const Eigen::Matrix3d r = q.rotation.toRotationMatrix();
  for (std::size_t k = 0; k < anchors_.size(); ++k) {
    const Eigen::Vector3d p = r * anchors_[k] + q.translation;
    out[3 * k] = p.x();
    out[3 * k + 1] = p.y();
    out[3 * k + 2] = p.z();
  }
}

void DispKdTree::clear() {
  poses_.clear();
  coords_.clear();
  buffer_.clear();
  trees_.clear();
  scale_ = 0;
}

std::size_t DispKdTree::memory_bytes() const {
  std::size_t b = poses_.capacity() * sizeof(geometry::Pose) + coords_.capacity() * sizeof(double) +
                  buffer_.capacity() * sizeof(std::uint32_t);
  for (const auto& t : trees_)
    b += t.ids.capacity() * sizeof(std::uint32_t) + t.nodes.capacity() * sizeof(Node) +
         (t.boxes.capacity() + t.coords.capacity()) * sizeof(double);
  return b;
}

void DispKdTree::add(const geometry::Pose& q) {
  if (poses_.size() >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("DispKdTree: too many poses");
  const auto id = static_cast<std::uint32_t>(poses_.size());
  poses_.push_back(q);
  const std::size_t at = coords_.size();
  coords_.resize(at + dim_);
  anchor_coords(q, &coords_[at]);
  for (std::size_t k = 0; k < dim_; ++k) scale_ = std::max(scale_, std::abs(coords_[at + k]));
  buffer_.push_back(id);
  if (buffer_.size() < kBufferSize) return;
  // Binary counter: merge the buffer with trees 0, 1, ... until an empty slot.
  std::vector<std::uint32_t> carry;
  carry.swap(buffer_);
  std::size_t i = 0;
  for (; i < trees_.size() && !trees_[i].empty(); ++i) {
    carry.insert(carry.end(), trees_[i].ids.begin(), trees_[i].ids.end());
    trees_[i] = Tree{};
  }
  if (i == trees_.size()) trees_.emplace_back();
  build(trees_[i], std::move(carry));
}

void DispKdTree::build(Tree& tree, std::vector<std::uint32_t> ids) const {
  tree.ids = std::move(ids);
  std::sort(tree.ids.begin(), tree.ids.end());  // the structure does not depend on merge order
  tree.nodes.clear();
  tree.boxes.clear();
  const std::size_t expected = 2 * tree.ids.size() / kLeafSize + 2;
  tree.nodes.reserve(expected);
  tree.boxes.reserve(expected * 2 * dim_);
  build_node(tree, 0, static_cast<std::uint32_t>(tree.ids.size()));
  tree.coords.resize(tree.ids.size() * dim_);
  for (std::size_t i = 0; i < tree.ids.size(); ++i) std::copy_n(coords(tree.ids[i]), dim_, &tree.coords[i * dim_]);
}

std::int32_t DispKdTree::build_node(Tree& tree, std::uint32_t begin, std::uint32_t end) const {
  const auto index = static_cast<std::int32_t>(tree.nodes.size());
  tree.nodes.emplace_back();
  const std::size_t box_at = tree.boxes.size();
  tree.boxes.resize(box_at + 2 * dim_);
  double* lo = &tree.boxes[box_at];
  double* hi = lo + dim_;
  std::fill(lo, lo + dim_, kInf);
  std::fill(hi, hi + dim_, -kInf);
  for (std::uint32_t i = begin; i < end; ++i) {
    const double* p = coords(tree.ids[i]);
    for (std::size_t k = 0; k < dim_; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  std::size_t dim = 0;
  double spread = -1;
  for (std::size_t k = 0; k < dim_; ++k)
    if (hi[k] - lo[k] > spread) {
      spread = hi[k] - lo[k];
      dim = k;
    }
  Node n;
  n.begin = begin;
  n.end = end;
  if (end - begin > kLeafSize && spread > 0) {
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(tree.ids.begin() + begin, tree.ids.begin() + mid, tree.ids.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                       const double va = coords(a)[dim], vb = coords(b)[dim];
                       return va < vb || (va == vb && a < b);
                     });
    n.left = build_node(tree, begin, mid);
    n.right = build_node(tree, mid, end);
  }
  tree.nodes[static_cast<std::size_t>(index)] = n;
  return index;
}

template <class Visit>
void DispKdTree::search(const geometry::Pose& q, Visit& visit) const {
  const Search s(*this, q);
  auto candidate = [&](std::uint32_t id, const double* p) {
    ++counters_.embedded_distances;
    const double limit = s.threshold(visit.bound());
    if (s.point_bound(p, limit) > limit) return;
    ++counters_.exact_distances;
    visit.consider(id);
  };
  for (std::uint32_t id : buffer_) candidate(id, coords(id));

  // Best first over the nodes of all trees, by their bound.
  struct Entry {
    double lb2;  // squared lower bound
    std::uint32_t tree;
    std::int32_t node;
    bool operator>(const Entry& o) const {
      if (lb2 != o.lb2) return lb2 > o.lb2;
      if (tree != o.tree) return tree > o.tree;
      return node > o.node;
    }
  };
  std::vector<Entry> storage;
  storage.reserve(64);
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open(std::greater<Entry>(), std::move(storage));
  auto box = [&](const Tree& t, std::int32_t node) {
    ++counters_.box_bounds;
    const double* lo = &t.boxes[static_cast<std::size_t>(node) * 2 * dim_];
    return s.box_bound(lo, lo + dim_);
  };
  for (std::size_t t = 0; t < trees_.size(); ++t)
    if (!trees_[t].empty()) open.push({box(trees_[t], 0), static_cast<std::uint32_t>(t), 0});
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    if (top.lb2 > s.threshold(visit.bound())) break;  // every remaining node is at least this far
    const Tree& tree = trees_[top.tree];
    const Node& n = tree.nodes[static_cast<std::size_t>(top.node)];
    if (n.left < 0) {
      for (std::uint32_t i = n.begin; i < n.end; ++i) candidate(tree.ids[i], &tree.coords[i * dim_]);
      continue;
    }
    const double limit = s.threshold(visit.bound());
    for (std::int32_t c : {n.left, n.right}) {
      const double lb2 = box(tree, c);
      if (!(lb2 > limit)) open.push({lb2, top.tree, c});
    }
  }
}

Neighbor DispKdTree::nearest(const geometry::Pose& q) const {
  if (poses_.empty()) throw std::logic_error("nearest() on an empty set");
  ++counters_.queries;
  struct Visit {
    const DispKdTree& self;
    const geometry::Pose& q;
    Neighbor best{std::numeric_limits<std::size_t>::max(), kInf};
    double bound() const { return best.distance; }
    void consider(std::uint32_t id) {
      const Neighbor n{id, self.metric_->distance_capped(q, self.poses_[id], best.distance)};
      if (n < best) best = n;
    }
  } visit{*this, q};
  search(q, visit);
  return visit.best;
}

std::vector<Neighbor> DispKdTree::k_nearest(const geometry::Pose& q, std::size_t k) const {
  ++counters_.queries;
  if (k == 0 || poses_.empty()) return {};
  struct Visit {
    const DispKdTree& self;
    const geometry::Pose& q;
    std::size_t k;
    std::priority_queue<Neighbor> heap;  // top: the worst kept
    double bound() const { return heap.size() < k ? kInf : heap.top().distance; }
    void consider(std::uint32_t id) {
      const Neighbor n{id, self.metric_->distance_capped(q, self.poses_[id], bound())};
      if (heap.size() < k) {
        heap.push(n);
      } else if (n < heap.top()) {
        heap.pop();
        heap.push(n);
      }
    }
  } visit{*this, q, k, {}};
  search(q, visit);
  std::vector<Neighbor> out;
  out.reserve(visit.heap.size());
  while (!visit.heap.empty()) {
    out.push_back(visit.heap.top());
    visit.heap.pop();
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<Neighbor> DispKdTree::within_radius(const geometry::Pose& q, double radius) const {
  ++counters_.queries;
  if (!(radius >= 0)) return {};
  struct Visit {
    const DispKdTree& self;
    const geometry::Pose& q;
    double radius;
    std::vector<Neighbor> found;
    double bound() const { return radius; }
    void consider(std::uint32_t id) {
      const double d = self.metric_->distance_capped(q, self.poses_[id], radius);
      if (d <= radius) found.push_back({id, d});
    }
  } visit{*this, q, radius, {}};
  search(q, visit);
  std::sort(visit.found.begin(), visit.found.end());
  return visit.found;
}

}  // namespace rrrt::planning

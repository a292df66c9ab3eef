#include "planning/disp_kd_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace rrrt::planning {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative margin on lower bounds (see the class comment on rounding).
constexpr double kRel = 1e-12;

}  // namespace

/// One query: the query's embedding and the discard rule.
class DispKdTree::Search {
 public:
  Search(const geometry::DispMetric& metric, const geometry::Pose& q, double scale) {
    const auto e = metric.embed(q);
    double m = scale;
    for (int k = 0; k < kDim; ++k) {
      e_[static_cast<std::size_t>(k)] = e[static_cast<std::size_t>(k)];
      m = std::max(m, std::abs(e[static_cast<std::size_t>(k)]));
    }
    abs_margin_ = kRel * m;
  }
  /// True when a lower bound lb of DISP proves DISP > bound.
  bool discards(double lb, double bound) const { return lb * (1 - kRel) - abs_margin_ > bound; }
  double point_distance(const double* p) const {
    double s = 0;
    for (int k = 0; k < kDim; ++k) {
      const double d = p[k] - e_[static_cast<std::size_t>(k)];
      s += d * d;
    }
    return std::sqrt(s);
  }
  double box_distance(const Node& n) const {
    double s = 0;
    for (int k = 0; k < kDim; ++k) {
      const double x = e_[static_cast<std::size_t>(k)];
      const double lo = n.lo[static_cast<std::size_t>(k)], hi = n.hi[static_cast<std::size_t>(k)];
      const double d = x < lo ? lo - x : (x > hi ? x - hi : 0.0);
      s += d * d;
    }
    return std::sqrt(s);
  }

 private:
  std::array<double, kDim> e_{};
  double abs_margin_ = 0;
};

DispKdTree::DispKdTree(std::shared_ptr<const geometry::DispMetric> metric) : metric_(std::move(metric)) {
  if (!metric_) throw std::logic_error("DispKdTree: no metric");
}

void DispKdTree::clear() {
  poses_.clear();
  embeddings_.clear();
  buffer_.clear();
  trees_.clear();
  scale_ = 0;
}

std::size_t DispKdTree::memory_bytes() const {
  std::size_t b = poses_.capacity() * sizeof(geometry::Pose) + embeddings_.capacity() * sizeof(double) +
                  buffer_.capacity() * sizeof(std::uint32_t);
  for (const auto& t : trees_) b += t.ids.capacity() * sizeof(std::uint32_t) + t.nodes.capacity() * sizeof(Node);
  return b;
}

void DispKdTree::add(const geometry::Pose& q) {
  if (poses_.size() >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("DispKdTree: too many poses");
  const auto id = static_cast<std::uint32_t>(poses_.size());
  poses_.push_back(q);
  const auto e = metric_->embed(q);
  for (double x : e) {
    embeddings_.push_back(x);
    scale_ = std::max(scale_, std::abs(x));
  }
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
  tree.nodes.reserve(2 * tree.ids.size() / kLeafSize + 2);
  build_node(tree, 0, static_cast<std::uint32_t>(tree.ids.size()));
}

std::int32_t DispKdTree::build_node(Tree& tree, std::uint32_t begin, std::uint32_t end) const {
  const auto index = static_cast<std::int32_t>(tree.nodes.size());
  tree.nodes.emplace_back();
  Node n;
  n.begin = begin;
  n.end = end;
  n.lo.fill(kInf);
  n.hi.fill(-kInf);
  for (std::uint32_t i = begin; i < end; ++i) {
    const double* p = emb(tree.ids[i]);
    for (int k = 0; k < kDim; ++k) {
      n.lo[static_cast<std::size_t>(k)] = std::min(n.lo[static_cast<std::size_t>(k)], p[k]);
      n.hi[static_cast<std::size_t>(k)] = std::max(n.hi[static_cast<std::size_t>(k)], p[k]);
    }
  }
  int dim = 0;
  double spread = -1;
  for (int k = 0; k < kDim; ++k) {
    const double s = n.hi[static_cast<std::size_t>(k)] - n.lo[static_cast<std::size_t>(k)];
    if (s > spread) {
      spread = s;
      dim = k;
    }
  }
  if (end - begin > kLeafSize && spread > 0) {
    const std::uint32_t mid = begin + (end - begin) / 2;
    auto first = tree.ids.begin() + begin;
    std::nth_element(first, tree.ids.begin() + mid, tree.ids.begin() + end, [&](std::uint32_t a, std::uint32_t b) {
      const double va = emb(a)[dim], vb = emb(b)[dim];
      return va < vb || (va == vb && a < b);
    });
    n.left = build_node(tree, begin, mid);
    n.right = build_node(tree, mid, end);
  }
  tree.nodes[static_cast<std::size_t>(index)] = n;
  return index;
}

template <class Visit>
void DispKdTree::search(const geometry::Pose&, Search& s, Visit&& visit) const {
  auto candidate = [&](std::uint32_t id) {
    ++counters_.embedded_distances;
    if (s.discards(s.point_distance(emb(id)), visit.bound())) return;
    ++counters_.exact_distances;
    visit.consider(id);
  };
  for (std::uint32_t id : buffer_) candidate(id);

  struct Entry {
    double lb;
    std::uint32_t tree;
    std::int32_t node;
    bool operator>(const Entry& o) const {
      if (lb != o.lb) return lb > o.lb;
      if (tree != o.tree) return tree > o.tree;
      return node > o.node;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (std::size_t t = 0; t < trees_.size(); ++t)
    if (!trees_[t].empty()) open.push({s.box_distance(trees_[t].nodes[0]), static_cast<std::uint32_t>(t), 0});
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    if (s.discards(top.lb, visit.bound())) break;  // every remaining node is at least this far
    const Tree& tree = trees_[top.tree];
    const Node& n = tree.nodes[static_cast<std::size_t>(top.node)];
    if (n.left < 0) {
      for (std::uint32_t i = n.begin; i < n.end; ++i) candidate(tree.ids[i]);
      continue;
    }
    for (std::int32_t c : {n.left, n.right}) {
      const double lb = s.box_distance(tree.nodes[static_cast<std::size_t>(c)]);
      if (!s.discards(lb, visit.bound())) open.push({lb, top.tree, c});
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
  Search s(*metric_, q, scale_);
  search(q, s, visit);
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
  Search s(*metric_, q, scale_);
  search(q, s, visit);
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
  if (!(radius >= 0)) return {};
  Search s(*metric_, q, scale_);
  search(q, s, visit);
  std::sort(visit.found.begin(), visit.found.end());
  return visit.found;
}

}  // namespace rrrt::planning

#include "planning/certification/certification_order.h"

namespace rrrt::planning {

void CertificationOrder::added(std::int64_t parent, double edge_length) {
  const std::size_t id = depth_.size();
  const bool root = parent < 0;
  depth_.push_back(root ? 0.0 : depth_[static_cast<std::size_t>(parent)] + edge_length);
  handed_.push_back(root ? 1 : 0);
  if (depth_[id] <= depth_[deepest_]) return;
  // Growing the deepest chain by one edge (the common case) keeps the chain.
  if (chain_of_ == deepest_ && parent == static_cast<std::int64_t>(deepest_)) {
    chain_.push_front(id);
    chain_of_ = id;
  }
  deepest_ = id;
}

std::optional<std::size_t> CertificationOrder::next(const std::vector<TreeVertex>& vertices) {
  if (depth_.empty()) return std::nullopt;
  if (chain_of_ != deepest_) {
    chain_.clear();
    for (std::int64_t v = static_cast<std::int64_t>(deepest_); v >= 0 && !handed_[static_cast<std::size_t>(v)];
         v = vertices[static_cast<std::size_t>(v)].parent)
      chain_.push_back(static_cast<std::size_t>(v));
    chain_of_ = deepest_;
  }
  while (!chain_.empty()) {
    const std::size_t v = chain_.back();
    chain_.pop_back();
    if (handed_[v] || vertices[v].pruned) continue;
    handed_[v] = 1;
    return v;
  }
  for (; oldest_ < depth_.size(); ++oldest_) {
    if (handed_[oldest_] || vertices[oldest_].pruned) continue;
    handed_[oldest_] = 1;
    return oldest_;
  }
  return std::nullopt;
}

void CertificationOrder::clear() { *this = CertificationOrder{}; }

}  // namespace rrrt::planning

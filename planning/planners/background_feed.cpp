#include "planning/planners/tree_planner.h"

#include <optional>

namespace rrrt::planning {

std::uint64_t TreePlanner::edge_key(int tree, std::size_t child) {
  return (static_cast<std::uint64_t>(tree) << 40) | static_cast<std::uint64_t>(child);
}

void TreePlanner::feed_background() {
  // Only a few motions ahead of the worker: the order is decided as late as
  // possible, when the frontier it follows is known.
  constexpr std::size_t kLookahead = 8;
  if (!background_) return;
  const int trees = mode_ == TreeMode::Bidirectional ? 2 : 1;
  while (background_->backlog() < kLookahead) {
    std::optional<std::size_t> child;
    int t = 0;
    for (int k = 0; k < trees && !child; ++k) {
      t = (feed_turn_ + k) % trees;
      child = trees_[t].order.next(trees_[t].vertices);
    }
    if (!child) return;
    feed_turn_ = (t + 1) % trees;
    const std::vector<TreeVertex>& vs = trees_[t].vertices;
    background_->submit(edge_key(t, *child), vs[static_cast<std::size_t>(vs[*child].parent)].pose, vs[*child].pose);
  }
}

}  // namespace rrrt::planning

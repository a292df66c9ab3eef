#include "planning/planners/tree_planner.h"

#include "planning/planners/active_tree_host.h"
#include "planning/planners/tree_planner_helpers.h"

namespace rrrt::planning {

using tree_planner_helpers::same_pose;

void TreePlanner::queue_join(const geometry::Pose& q, std::size_t id, VertexTag& tag) {
  if (tag == VertexTag::Start || tag == VertexTag::Goal) return;
  if (mode_ == TreeMode::Single) {
    if (same_pose(q, query_.goal)) {
      tag = VertexTag::Goal;
      pending_joins_.push_back({id, kNoVertex});
    }
    return;
  }
  // Reaching the other tree: the connect step's target, or its root (a
  // goal-biased sample).
  const Tree& other = trees_[1 - active_];
  std::size_t peer = kNoVertex;
  if (connect_target_ != nullptr && same_pose(q, *connect_target_))
    peer = connect_peer_;
  else if (!other.vertices.empty() && same_pose(q, other.vertices[0].pose))
    peer = 0;
  if (peer != kNoVertex) pending_joins_.push_back(active_ == 0 ? Join{id, peer} : Join{peer, id});
}

void TreePlanner::connect_step(std::size_t new_vertex) {
  const int grown = active_;
  const geometry::Pose target = trees_[grown].vertices[new_vertex].pose;  // a copy: the vector may grow
  active_ = 1 - grown;
  connect_target_ = &target;
  connect_peer_ = new_vertex;
  strategy_->extend(target, false, *host_);
  connect_target_ = nullptr;
  active_ = grown;
}

void TreePlanner::settle_pending_joins() {
  while (!pending_joins_.empty() && solution_.empty() && !cannot_certify_) {
    const Join j = pending_joins_.front();
    pending_joins_.erase(pending_joins_.begin());
    if (trees_[0].vertices[j.start_vertex].pruned ||
        (j.goal_vertex != kNoVertex && trees_[1].vertices[j.goal_vertex].pruned))
      continue;
    if (try_join(j) == JoinOutcome::Interrupted) break;
  }
}

}  // namespace rrrt::planning

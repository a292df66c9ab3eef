#include "planning/planners/tree_planner.h"

namespace rrrt::planning {

void TreePlanner::publish(PlannerStatus status, StopReason reason) {
  result_.planner = name_;
  result_.status = status;
  result_.stop_reason = reason;
  result_.path_certified = status == PlannerStatus::CertifiedSolution;
  result_.path = status == PlannerStatus::CertifiedSolution    ? solution_
                 : status == PlannerStatus::SolvedNotCertified ? failed_path_
                                                               : std::vector<geometry::Pose>{};
  // The start tree, then the goal tree with its parents offset.
  result_.tree = trees_[0].vertices;
  const auto offset = static_cast<std::int64_t>(trees_[0].vertices.size());
  for (TreeVertex v : trees_[1].vertices) {
    if (v.parent >= 0) v.parent += offset;
    result_.tree.push_back(v);
  }
  result_.stats = stats_;
  result_.stats.tree_size = result_.tree.size();
  result_.stats.memory_bytes = progress().memory_bytes;
  double length = 0;
  for (std::size_t i = 1; i < result_.path.size(); ++i)
    length += context_->space->distance(result_.path[i - 1], result_.path[i]);
  result_.stats.path_length = length;
  result_.seed = seed_;
  result_.settings = parameters_.snapshot();
  switch (status) {
    case PlannerStatus::CertifiedSolution: result_.message = "path found and certified"; break;
    case PlannerStatus::SolvedNotCertified:
    case PlannerStatus::InvalidStart:
    case PlannerStatus::InvalidGoal: result_.message = failure_message_; break;
    default: result_.message = "no path yet (" + to_string(reason) + ")"; break;
  }
}

}  // namespace rrrt::planning

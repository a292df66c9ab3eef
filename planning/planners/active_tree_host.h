#pragma once
// The ExtensionHost a TreePlanner hands its extension strategy.
#include "planning/planners/extension_strategy.h"
#include "planning/planners/tree_planner.h"

#include <cstddef>
#include <vector>

namespace rrrt::planning {

/// Forwards a strategy's calls to the planner's run state, on the active
/// tree (the one being grown now), and composes the standard RRT extension
/// from the planner's local planner.
class TreePlanner::ActiveTreeHost : public ExtensionHost {
 public:
  explicit ActiveTreeHost(TreePlanner& planner) : p_(planner) {}
  const Se3Space& space() const override { return *p_.context_->space; }
  const PlanningContext& context() const override { return *p_.context_; }
  const PlanningQuery& query() const override { return p_.query_; }
  const ParameterSet& parameters() const override { return p_.parameters_; }
  LocalPlanner& local_planner() override { return *p_.local_; }
  MeteredBackend& backend() override { return *p_.checker_; }
  Rng& rng() override { return *p_.rng_; }
  PlannerStatistics& statistics() override { return p_.stats_; }
  const std::vector<TreeVertex>& vertices() const override { return p_.trees_[p_.active_].vertices; }
  Neighbor nearest(const geometry::Pose& q) override { return p_.nearest(q); }
  std::vector<Neighbor> k_nearest(const geometry::Pose& q, std::size_t k) override { return p_.k_nearest(q, k); }
  std::vector<Neighbor> within_radius(const geometry::Pose& q, double radius) override {
    return p_.within_radius(q, radius);
  }
  std::size_t add_vertex(const geometry::Pose& q, std::size_t parent, VertexTag tag) override {
    return p_.add_vertex(q, parent, tag);
  }
  Extension extend_from(std::size_t from, const geometry::Pose& target, VertexTag tag, ExtendStop stop) override;
  Extension extend(const geometry::Pose& target, VertexTag tag, ExtendStop stop) override;
  bool should_stop() override { return p_.should_stop(); }
  const Termination& termination() const override;
  Progress progress() const override { return p_.progress(); }

 private:
  TreePlanner& p_;
};

}  // namespace rrrt::planning

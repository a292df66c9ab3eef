#pragma once
// The reference nearest-neighbour structure: every query scans every pose.
#include "planning/nearest/nearest_neighbors.h"

namespace rrrt::planning {

/// Exact by construction: DispMetric::distance to every stored pose, then the
/// Neighbor order. O(n) DISP evaluations per query; the reference the fast
/// structures are tested against.
class BruteForceNearest : public NearestNeighbors {
 public:
  explicit BruteForceNearest(std::shared_ptr<const geometry::DispMetric> metric);
  std::string name() const override { return "brute"; }
  void add(const geometry::Pose& q) override { poses_.push_back(q); }
  std::size_t size() const override { return poses_.size(); }
  void clear() override { poses_.clear(); }
  const geometry::Pose& pose(std::size_t id) const override { return poses_.at(id); }
  Neighbor nearest(const geometry::Pose& q) const override;
  std::vector<Neighbor> k_nearest(const geometry::Pose& q, std::size_t k) const override;
  std::vector<Neighbor> within_radius(const geometry::Pose& q, double radius) const override;
  std::size_t memory_bytes() const override { return poses_.capacity() * sizeof(geometry::Pose); }

 private:
  std::shared_ptr<const geometry::DispMetric> metric_;
  std::vector<geometry::Pose> poses_;
};

}  // namespace rrrt::planning

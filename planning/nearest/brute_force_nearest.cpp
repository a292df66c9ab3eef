#include "planning/nearest/brute_force_nearest.h"

#include "geometry/input_error.h"
#include "planning/nearest/disp_kd_tree.h"

#include <algorithm>
#include <stdexcept>

namespace rrrt::planning {

BruteForceNearest::BruteForceNearest(std::shared_ptr<const geometry::DispMetric> metric) : metric_(std::move(metric)) {
  if (!metric_) throw std::logic_error("BruteForceNearest: no metric");
}

Neighbor BruteForceNearest::nearest(const geometry::Pose& q) const {
  if (poses_.empty()) throw std::logic_error("nearest() on an empty set");
  ++counters_.queries;
  Neighbor best{0, metric_->distance(q, poses_[0])};
  for (std::size_t i = 1; i < poses_.size(); ++i) {
    const Neighbor n{i, metric_->distance(q, poses_[i])};
    if (n < best) best = n;
  }
  counters_.exact_distances += poses_.size();
  return best;
}

std::vector<Neighbor> BruteForceNearest::k_nearest(const geometry::Pose& q, std::size_t k) const {
  ++counters_.queries;
  std::vector<Neighbor> all;
  all.reserve(poses_.size());
  for (std::size_t i = 0; i < poses_.size(); ++i) all.push_back({i, metric_->distance(q, poses_[i])});
  counters_.exact_distances += poses_.size();
  k = std::min(k, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k), all.end());
  all.resize(k);
  return all;
}

std::vector<Neighbor> BruteForceNearest::within_radius(const geometry::Pose& q, double radius) const {
  ++counters_.queries;
  std::vector<Neighbor> out;
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    const double d = metric_->distance(q, poses_[i]);
    if (d <= radius) out.push_back({i, d});
  }
  counters_.exact_distances += poses_.size();
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> nearest_neighbor_names() { return {"kdtree", "brute"}; }

std::unique_ptr<NearestNeighbors> make_nearest_neighbors(const std::string& name,
                                                         std::shared_ptr<const geometry::DispMetric> metric) {
  if (name == "kdtree") return std::make_unique<DispKdTree>(std::move(metric));
  if (name == "brute") return std::make_unique<BruteForceNearest>(std::move(metric));
  throw InputError("unknown nearest-neighbour structure '" + name + "' (expected kdtree or brute)");
}

}  // namespace rrrt::planning

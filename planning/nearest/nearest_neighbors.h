#pragma once
// Nearest neighbours under DISP: exact answers, swappable structures.
#include "geometry/disp.h"
#include "geometry/pose.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rrrt::planning {

/// One answer: the id of a stored pose and its DISP to the query.
struct Neighbor {
  std::size_t id = 0;
  double distance = 0;
  /// The order every structure uses: distance, then id (ties go to the
  /// earlier insertion), so all structures give identical answers.
  bool operator<(const Neighbor& o) const { return distance < o.distance || (distance == o.distance && id < o.id); }
  bool operator==(const Neighbor& o) const { return id == o.id && distance == o.distance; }
};

/// Work counters (for benchmarks; mutable through const queries, so a
/// structure must not be queried from several threads while counting).
struct NearestNeighborCounters {
  std::uint64_t queries = 0;
  std::uint64_t exact_distances = 0;     ///< DISP evaluations (capped or not)
  std::uint64_t embedded_distances = 0;  ///< cheap lower-bound evaluations
  std::uint64_t box_bounds = 0;          ///< lower bounds of index nodes (kd-tree boxes)
};

/// A growing set of poses (ids 0, 1, 2, ... in insertion order) answering
/// exact nearest, k-nearest and radius queries under the DISP metric.
///
/// Exact means: the same answer as brute force over all stored poses with
/// DispMetric::distance and the Neighbor order (distance, then id), bit for
/// bit. Queries on an empty set: nearest() throws std::logic_error, the
/// others return nothing.
class NearestNeighbors {
 public:
  virtual ~NearestNeighbors() = default;
  virtual std::string name() const = 0;

  /// Stores q with id size().
  virtual void add(const geometry::Pose& q) = 0;
  virtual std::size_t size() const = 0;
  virtual void clear() = 0;
  virtual const geometry::Pose& pose(std::size_t id) const = 0;

  virtual Neighbor nearest(const geometry::Pose& q) const = 0;
  /// The min(k, size()) nearest, sorted by the Neighbor order.
  virtual std::vector<Neighbor> k_nearest(const geometry::Pose& q, std::size_t k) const = 0;
  /// All with distance <= radius, sorted by the Neighbor order.
  virtual std::vector<Neighbor> within_radius(const geometry::Pose& q, double radius) const = 0;

  /// Bytes held (estimate, for memory limits).
  virtual std::size_t memory_bytes() const = 0;
  const NearestNeighborCounters& counters() const { return counters_; }
  void reset_counters() const { counters_ = NearestNeighborCounters{}; }

 protected:
  mutable NearestNeighborCounters counters_;
};

/// Names accepted by make_nearest_neighbors: "kdtree" (default), "brute".
std::vector<std::string> nearest_neighbor_names();

/// Builds the structure `name` over `metric`; throws InputError for an unknown name.
std::unique_ptr<NearestNeighbors> make_nearest_neighbors(const std::string& name,
                                                         std::shared_ptr<const geometry::DispMetric> metric);

}  // namespace rrrt::planning

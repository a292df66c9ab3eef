#pragma once
// The contact query's leaf: the feature pairs of one robot triangle and one
// obstacle triangle within eps, with exact sides.
//
// Internal to geometry/cgal/ (includes CGAL through cgal_types.h).
#include "geometry/cgal/cgal_types.h"
#include "geometry/collision_backend.h"

#include <array>
#include <vector>

namespace rrrt::geometry::cgal {

/// One soup triangle as the features it really has: a triangle has 3
/// vertices, 3 edges and a face; a segment (collinear corners) its 2 extreme
/// vertices and 1 edge; a point 1 vertex. Zero-length edges and zero-area
/// faces never appear, so nothing downstream divides by zero.
struct FeatureSet {
  std::array<Point, 3> corner;  ///< world frame (posed for the robot), mesh order
  std::array<int, 3> id{};      ///< mesh vertex index of each corner
  int num_vertices = 0;         ///< vertices: corner[vertex[k]], k < num_vertices
  std::array<int, 3> vertex{};
  int num_edges = 0;  ///< edges: (edge[k][0], edge[k][1]) corner slots
  std::array<std::array<int, 2>, 3> edge{};
  bool face = false;  ///< the corners span a face (not collinear)
};

/// Classifies the corners exactly (CGAL::collinear, ordering along the line).
FeatureSet make_feature_set(const std::array<Point, 3>& corners, const std::array<int, 3>& ids);

/// Appends to `out` every feature pair of `robot` x `obstacle` whose
/// closest points lie within `eps` (double) and in the relative interiors of
/// both features (VF: the vertex projects into the closed face; EE: both
/// closest points interior to non-parallel edges; VE, EV: the closest point
/// interior to the edge and outside the face's prism; VV otherwise). Sides
/// come from exact orientation predicates on the given coordinates (see
/// ContactPair::exact_side); `ids` fills ContactPair::triangles.
void collect_contacts(const FeatureSet& robot, const FeatureSet& obstacle, const TrianglePair& ids, double eps,
                      std::vector<ContactPair>& out);

/// A feature pair's identity: kind, robot feature, obstacle index, obstacle
/// feature, edges in ascending vertex order (the same pair found from two
/// triangle pairs has one key).
using ContactKey = std::array<int, 8>;
ContactKey contact_key(const ContactPair& pair);

/// The `capacity` closest distinct feature pairs seen so far, by separation:
/// while it is full, no pair farther than worst() can be among the closest
/// `capacity` of a query, so the walk skips boxes beyond it.
class ClosestContacts {
 public:
  explicit ClosestContacts(std::size_t capacity) : capacity_(capacity) {}
  void offer(const ContactPair& pair);
  bool full() const { return entries_.size() >= capacity_; }
  /// The largest separation held (meaningful when full()).
  double worst() const { return worst_; }

 private:
  struct Entry {
    ContactKey key;
    double separation;
  };
  std::size_t capacity_;
  std::vector<Entry> entries_;
  double worst_ = 0;
};

/// Removes duplicates (the same feature pair found from several triangle
/// pairs; the first found stays), sorts closest first (ties by key) and
/// keeps `max_pairs`; returns true when pairs were dropped.
bool finish_contacts(std::vector<ContactPair>& pairs, std::size_t max_pairs);

}  // namespace rrrt::geometry::cgal

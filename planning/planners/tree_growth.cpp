#include "planning/planners/tree_planner.h"

#include "planning/planners/tree_planner_helpers.h"

namespace rrrt::planning {

using tree_planner_helpers::Clock;
using tree_planner_helpers::seconds_since;

namespace {

// A nearest-neighbour structure's ids made tree vertex ids.
void to_vertex_ids(const std::vector<std::size_t>& ids, Neighbor& n) { n.id = ids[n.id]; }
void to_vertex_ids(const std::vector<std::size_t>& ids, std::vector<Neighbor>& out) {
  for (Neighbor& n : out) to_vertex_ids(ids, n);
}

}  // namespace

std::size_t TreePlanner::add_vertex(const geometry::Pose& q, std::size_t parent, VertexTag tag) {
  Tree& t = active();
  TreeVertex v;
  v.pose = q;
  v.parent = parent == kNoVertex ? -1 : static_cast<std::int64_t>(parent);
  v.tag = tag;
  v.time = elapsed();
  const std::size_t id = t.vertices.size();
  queue_join(q, id, v.tag);
  if (background_) {
    // The order and its edge lengths only serve the background certifier.
    t.order.added(v.parent, parent == kNoVertex ? 0.0 : context_->space->distance(t.vertices[parent].pose, q));
  }
  t.vertices.push_back(v);
  t.nn->add(q);
  t.nn_to_vertex.push_back(id);
  feed_background();
  return id;
}

template <class Query>
auto TreePlanner::query_nearest(Query&& query) {
  const auto t0 = Clock::now();
  const NearestNeighbors& nn = *active().nn;
  const NearestNeighborCounters before = nn.counters();
  auto out = query(nn);
  to_vertex_ids(active().nn_to_vertex, out);
  const NearestNeighborCounters& after = nn.counters();
  stats_.nearest_time += seconds_since(t0);
  ++stats_.nearest_count;
  stats_.nearest_bounds += after.embedded_distances - before.embedded_distances + after.box_bounds - before.box_bounds;
  stats_.nearest_distances += after.exact_distances - before.exact_distances;
  return out;
}

Neighbor TreePlanner::nearest(const geometry::Pose& q) {
  return query_nearest([&](const NearestNeighbors& nn) { return nn.nearest(q); });
}

std::vector<Neighbor> TreePlanner::k_nearest(const geometry::Pose& q, std::size_t k) {
  return query_nearest([&](const NearestNeighbors& nn) { return nn.k_nearest(q, k); });
}

std::vector<Neighbor> TreePlanner::within_radius(const geometry::Pose& q, double radius) {
  return query_nearest([&](const NearestNeighbors& nn) { return nn.within_radius(q, radius); });
}

}  // namespace rrrt::planning

#include "planning/base/planner_result.h"

#include <algorithm>

namespace rrrt::planning {

std::uint64_t query_work(std::uint64_t collision_tests, std::uint64_t proximity_tests, std::uint64_t queries) {
  constexpr std::uint64_t kPerQuery = 10;  // posing the robot, the call itself
  return collision_tests + 4 * proximity_tests + kPerQuery * queries;
}

std::uint64_t search_work(const PlannerStatistics& s) {
  // A nearest-neighbour query's parts in the same units as a collision-walk
  // test, weighted by their relative cost on the shared problems and notch
  // (a query, a bound, an exact DISP). Charging a query by the log of the
  // tree's size instead undercounted the queries of large trees.
  constexpr std::uint64_t kPerNearest = 25, kPerExactDisp = 6;
  const std::uint64_t all = query_work(s.collision_tests, s.proximity_tests,
                                       s.collision_count + s.clearance_count + s.distance_count + s.contact_count) +
                            kPerNearest * s.nearest_count + s.nearest_bounds * 2 / 5 +
                            kPerExactDisp * s.nearest_distances;
  return all - std::min(all, s.certification_work);
}

std::string to_string(VertexTag tag) {
  switch (tag) {
    case VertexTag::Start: return "start";
    case VertexTag::FreeSample: return "free";
    case VertexTag::Contact: return "contact";
    case VertexTag::Retracted: return "retracted";
    case VertexTag::Enhancement: return "enhancement";
    case VertexTag::Goal: return "goal";
  }
  return "unknown";
}

bool parse_vertex_tag(const std::string& word, VertexTag& tag) {
  for (VertexTag t : {VertexTag::Start, VertexTag::FreeSample, VertexTag::Contact, VertexTag::Retracted,
                      VertexTag::Enhancement, VertexTag::Goal})
    if (to_string(t) == word) {
      tag = t;
      return true;
    }
  return false;
}

}  // namespace rrrt::planning

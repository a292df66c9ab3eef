#include "planning/planner_result.h"

#include <algorithm>
#include <cmath>

namespace rrrt::planning {

std::uint64_t query_work(std::uint64_t collision_tests, std::uint64_t proximity_tests, std::uint64_t queries) {
  constexpr std::uint64_t kPerQuery = 10;  // posing the robot, the call itself
  return collision_tests + 4 * proximity_tests + kPerQuery * queries;
}

std::uint64_t search_work(const PlannerStatistics& s, std::size_t tree_size) {
  const double nearest = 16.0 * std::log2(2.0 + static_cast<double>(tree_size));
  const std::uint64_t all =
      query_work(s.collision_tests, s.proximity_tests,
                 s.collision_count + s.clearance_count + s.distance_count + s.contact_count) +
      static_cast<std::uint64_t>(nearest * static_cast<double>(s.nearest_count));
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

#include "planning/planner_result.h"

#include <cmath>

namespace rrrt::planning {

std::uint64_t search_work(const PlannerStatistics& s, std::size_t tree_size) {
  constexpr std::uint64_t kPerQuery = 10;  // posing the robot, the call itself
  const double nearest = 16.0 * std::log2(2.0 + static_cast<double>(tree_size));
  return s.collision_tests + 4 * s.proximity_tests +
         kPerQuery * (s.collision_count + s.clearance_count + s.distance_count + s.contact_count) +
         static_cast<std::uint64_t>(nearest * static_cast<double>(s.nearest_count));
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

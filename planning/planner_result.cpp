#include "planning/planner_result.h"

namespace rrrt::planning {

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

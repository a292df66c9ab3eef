#pragma once
// The order in which a search tree's edges go to the background certifier:
// the edges most likely to end up on the found path first.
#include "planning/base/planner_result.h"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace rrrt::planning {

/// A found path is the root chain of a vertex at the search's frontier, so
/// the edges of the root chain of the tree's deepest vertex (the longest
/// motion from the root) are handed over first, root end first; once all of
/// them are, the rest oldest first. The order decides only when an edge is
/// certified, never its answer (certification is a pure function of the
/// motion), so trees and paths are the same in any order.
class CertificationOrder {
 public:
  /// Vertex number size() joins the tree: its parent (-1 for a root, which
  /// has no edge) and its edge's motion length.
  void added(std::int64_t parent, double edge_length);
  /// The next edge (by its child vertex) not handed over yet, now handed
  /// over; nothing when every edge of a live vertex is. Pruned vertices
  /// (`vertices`, the tree) are skipped.
  std::optional<std::size_t> next(const std::vector<TreeVertex>& vertices);
  void clear();

 private:
  std::vector<double> depth_;  // motion length from the root
  std::vector<char> handed_;   // roots count as handed over
  std::size_t deepest_ = 0;
  // The deepest vertex's unhanded chain, below its first handed ancestor:
  // back() the edge nearest the root. Built for chain_of_.
  std::deque<std::size_t> chain_;
  std::size_t chain_of_ = SIZE_MAX;
  std::size_t oldest_ = 0;  // vertices before it are all handed over
};

}  // namespace rrrt::planning

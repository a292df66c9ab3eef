#include "planning/planners/tree_planner.h"

namespace rrrt::planning {

void TreePlanner::prune(int tree, std::size_t vertex) {
  std::vector<TreeVertex>& vs = trees_[tree].vertices;
  vs[vertex].pruned = true;
  // Parents precede children, so one forward pass marks the whole subtree.
  for (std::size_t i = vertex + 1; i < vs.size(); ++i) {
    const auto parent = vs[i].parent;
    if (parent >= 0 && vs[static_cast<std::size_t>(parent)].pruned) vs[i].pruned = true;
  }
  rebuild_nearest(trees_[tree]);
}

void TreePlanner::rebuild_nearest(Tree& tree) {
  tree.nn->clear();
  tree.nn_to_vertex.clear();
  for (std::size_t i = 0; i < tree.vertices.size(); ++i)
    if (!tree.vertices[i].pruned) {
      tree.nn->add(tree.vertices[i].pose);
      tree.nn_to_vertex.push_back(i);
    }
}

}  // namespace rrrt::planning

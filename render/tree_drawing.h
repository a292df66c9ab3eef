#pragma once
// A planner's tree as the renderer needs it: poses, parents, tags, times.
#include "geometry/pose.h"

#include <string>
#include <vector>

namespace rrrt::render {

/// Node tags: how a planner made a node (DESIGN.md, "The planner"). Other
/// values are allowed and drawn as "other".
enum : int {
  kTagFreeSample = 0,   ///< a free sample q_r added as is (and the root)
  kTagContact = 1,      ///< q_c, the last free configuration before contact
  kTagRetracted = 2,    ///< q_d, produced by the retraction (Optimize)
  kTagEnhancement = 3,  ///< added by vertex enhancement
};

/// "free", "contact", "retracted", "enhancement", or "tag N".
std::string tag_name(int tag);

/// A tree of robot poses (one or more roots), in insertion order.
///
/// Invariants (checked by read_tree_file and by planning_figure): node i's
/// parent is -1 (a root) or an earlier node (0 <= parent < i), so the tree
/// has no cycles; rotations are unit quaternions; times are finite.
struct TreeDrawing {
  struct Node {
    geometry::Pose pose;  ///< robot pose, world frame
    int parent = -1;      ///< index of the parent node, -1 for a root
    int tag = kTagFreeSample;
    double time = 0.0;  ///< seconds since the planner started when the node was added
  };
  std::vector<Node> nodes;
};

}  // namespace rrrt::render

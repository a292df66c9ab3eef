#include "render/animation.h"

#include "render/planning_figure.h"

#include <algorithm>
#include <stdexcept>

namespace rrrt::render {

namespace {

/// Nodes shown at replay time t: the longest prefix inserted by t (times
/// need not be sorted: a node waits for every earlier one).
std::vector<double> running_max_times(const TreeDrawing& tree) {
  std::vector<double> out;
  double latest = 0.0;
  for (const auto& n : tree.nodes) out.push_back(latest = std::max(latest, n.time));
  return out;
}

}  // namespace

std::vector<AnimationFrame> animation_frames(const std::vector<geometry::Pose>& path,
                                             const std::vector<double>& cumulative,
                                             const std::optional<TreeDrawing>& tree, const AnimationRequest& request) {
  if (request.frames < 1) throw std::invalid_argument("animation_frames: at least one frame is needed");
  if (cumulative.size() != path.size())
    throw std::invalid_argument("animation_frames: one cumulative length per path pose is needed");
  const bool has_tree = tree && !tree->nodes.empty();
  const bool grow = request.grow && has_tree;
  if (path.empty() && !grow) throw std::invalid_argument("animation_frames: nothing moves (no path, no tree to grow)");
  const std::size_t all_nodes = has_tree ? tree->nodes.size() : 0;

  const int growth_frames = !grow ? 0 : path.empty() ? request.frames : std::max(1, request.frames / 2);
  const int motion_frames = request.frames - growth_frames;
  std::vector<AnimationFrame> frames;
  frames.reserve(static_cast<std::size_t>(request.frames));
  if (growth_frames > 0) {
    const std::vector<double> times = running_max_times(*tree);
    for (int g = 0; g < growth_frames; ++g) {
      AnimationFrame f;
      const double t = times.back() * (g + 1) / growth_frames;
      f.tree_nodes = g + 1 == growth_frames
                         ? all_nodes
                         : static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
      frames.push_back(f);
    }
  }
  const double total = path.empty() ? 0.0 : cumulative.back();
  for (int m = 0; m < motion_frames; ++m) {
    AnimationFrame f;
    const double u = motion_frames == 1 ? 1.0 : static_cast<double>(m) / (motion_frames - 1);
    f.robot = pose_at_length(path, cumulative, u * total);
    f.tree_nodes = all_nodes;
    f.show_path = true;
    frames.push_back(f);
  }
  for (std::size_t i = 0; i < frames.size(); ++i)
    frames[i].progress = frames.size() == 1 ? 1.0 : static_cast<double>(i) / static_cast<double>(frames.size() - 1);
  return frames;
}

TreeDrawing tree_prefix(const TreeDrawing& tree, std::size_t count) {
  TreeDrawing out;
  const std::size_t n = std::min(count, tree.nodes.size());
  out.nodes.assign(tree.nodes.begin(), tree.nodes.begin() + static_cast<std::ptrdiff_t>(n));
  return out;
}

}  // namespace rrrt::render

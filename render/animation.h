#pragma once
// The frames of a path animation: where the robot is in each frame and how
// much of the tree has grown (render/ draws them, render/video_encoder.h
// writes them). Metric-free: the caller measures the path.
#include "geometry/pose.h"
#include "render/tree_drawing.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace rrrt::render {

/// What one frame shows.
struct AnimationFrame {
  /// The moving robot; none during the tree's growth (the robot waits at
  /// the start, already drawn).
  std::optional<geometry::Pose> robot;
  /// The first `tree_nodes` nodes of the tree (insertion order): those
  /// inserted by the frame's replay time.
  std::size_t tree_nodes = 0;
  /// Whether the path is drawn (not while the tree grows).
  bool show_path = false;
  /// This frame's place in the whole video, 0 (first) to 1 (last): the
  /// camera's orbit follows it.
  double progress = 0.0;
};

/// The schedule of an animation.
struct AnimationRequest {
  int frames = 300;
  /// Replay the tree's growth first: the first half of the frames (all of
  /// them without a path) show the nodes inserted by time
  /// t_max (g + 1) / G in frame g of G, t_max the last insertion time; the
  /// rest move the robot with the whole tree drawn.
  bool grow = false;
};

/// The frames. The robot moves at constant speed in the path's length
/// measure: `cumulative[i]` is the length from path[0] to path[i] (one per
/// pose, nondecreasing; e.g. DISP summed over segments), and motion frame m
/// of M sits at length total m / (M - 1) (pose_at_length: the first at the
/// start, the last at the goal; one motion frame sits at the goal).
/// Without grow the tree (if any) is whole in every frame.
/// Throws std::invalid_argument for frames < 1, a cumulative list of
/// another size than the path, or neither a path nor (grow) a tree.
std::vector<AnimationFrame> animation_frames(const std::vector<geometry::Pose>& path,
                                             const std::vector<double>& cumulative,
                                             const std::optional<TreeDrawing>& tree, const AnimationRequest& request);

/// The tree's first `count` nodes (insertion order; parents come first, so
/// the prefix is a tree).
TreeDrawing tree_prefix(const TreeDrawing& tree, std::size_t count);

}  // namespace rrrt::render

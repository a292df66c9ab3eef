#pragma once
// Videos of a planning figure (`rrrt render --animate`, the Python module's
// render(animate=...)): the robot moving along the path, the tree's growth
// replayed, a camera orbit; frames drawn by render/ and written by
// render/video_encoder.h.
#include "common/args.h"

#include "datasets/problem_file.h"
#include "geometry/scene.h"
#include "render/planning_figure.h"
#include "render/video_encoder.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace rrrt::app {

/// --animate, --fps, --duration, --orbit, --grow, --poses-out, with their help.
std::vector<OptionSpec> animation_option_specs();

/// What the animation options ask for.
struct AnimationSettings {
  std::string out;  ///< the video file (.mp4, .webm or .gif)
  render::VideoFormat format = render::VideoFormat::kMp4;
  int fps = 30;
  double duration = 10.0;  ///< seconds
  int frames = 300;        ///< round(fps x duration), at least 1
  double orbit_deg = 0.0;  ///< camera azimuth turned over the whole video
  bool grow = false;
  std::string poses_out;  ///< empty: none written
};

/// Parses and checks the animation options and the figure options with the
/// video's size (default 1280x720; even for MP4 and WebM), before anything
/// is loaded. Throws InputError naming the option and the value.
AnimationSettings animation_settings(const Args& args);

/// The DISP length along `path` up to each pose: 0, then the running sum of
/// the exact DISP between consecutive poses (geometry::DispMetric). Empty
/// for an empty path.
std::vector<double> cumulative_disp(const geometry::TriangleMesh& robot, const std::vector<geometry::Pose>& path);

/// How an animation went.
struct AnimationReport {
  int frames = 0;
  int width = 0;
  int height = 0;
  double draw_seconds = 0.0;    ///< building and rendering every frame
  double encode_seconds = 0.0;  ///< encoding and writing
};

/// Draws every frame of `data` (its path and tree; start and goal are drawn
/// in every frame) as the figure options in `args` say and writes the video
/// atomically. The robot moves at constant speed in DISP: each path segment
/// takes time in proportion to the DISP between its end poses, and within a
/// segment the pose follows the local planner's motion at a constant rate
/// of its parameter (see render::animation_frames). The camera is fixed for
/// the whole video (with --fit content it fits every frame's content: the
/// obstacles, start, goal, path, tree and the robot at every frame's pose),
/// and turns by orbit_deg about the up axis from the first frame to the
/// last. --ghosts defaults to 0 in a video. `progress(done, total)` is
/// called after each frame. Throws InputError for bad input (e.g. neither a
/// path nor --grow with a tree), std::runtime_error when drawing or
/// encoding fails; no partial video is left.
AnimationReport write_animation(const Args& args, const AnimationSettings& settings, const datasets::Problem& problem,
                                const geometry::Scene& scene, const render::PlanningFigureData& data,
                                const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace rrrt::app

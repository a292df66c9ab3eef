#pragma once
// `rrrt view`: one self-contained HTML page of a problem (obstacles, the
// robot at start and goal, a path as an animation under a slider, a tree)
// drawn in the browser with three.js, which the page inlines: it opens with
// no network and no file beside it.
#include "datasets/problem_file.h"
#include "geometry/scene.h"
#include "render/planning_figure.h"

#include <Eigen/Core>

#include <string>

namespace rrrt::app {

/// The page's initial view and playback.
struct ViewerOptions {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< world up axis: a world axis (x, y or z)
  double azimuth_deg = 35.0;                      ///< rrrt render's orbit convention (render/camera.h)
  double elevation_deg = 25.0;
  double fov_deg = 30.0;       ///< vertical field of view, degrees
  double play_seconds = 10.0;  ///< the play button runs the path in this time
  bool translucent = false;    ///< obstacles see-through when the page opens (a checkbox)
};

/// The page for `data` (start, goal, path, tree; node values are not
/// drawn) over `scene`. Vertex data is packed as base64 little-endian
/// float32 (obstacles merged into one buffer, 9 floats a triangle, drawn in
/// one call); the robot's pose along the path follows its DISP length
/// (cumulative_disp), as a video does. Single precision: coordinates keep
/// about 7 significant digits, enough to draw, not to check.
std::string scene_viewer_html(const datasets::Problem& problem, const geometry::Scene& scene,
                              const render::PlanningFigureData& data, const ViewerOptions& options);

/// Writes the page atomically. Throws InputError when it cannot be written.
void write_scene_viewer(const std::string& html, const std::string& out);

}  // namespace rrrt::app

#pragma once
// The figure options `rrrt render` declares, shared with commands that draw
// figures too (`rrrt plan --render`) and with the Python module's render().
#include "common/args.h"

#include "datasets/problem_file.h"
#include "geometry/scene.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/planning_figure.h"

#include <string>

#include <vector>

namespace rrrt::app {

/// --size, --azimuth, --elevation, --zoom, --look-at, --up, --fit, --ortho,
/// --fov, --supersample, --transparent, --translucent, --ghosts, --color-by,
/// --frame-size, --no-frames, --no-outline, --line-scale, with their help
/// (defaults and units).
std::vector<OptionSpec> figure_option_specs();

/// The camera those options describe. --size WxH: each 1..16384 (default
/// 1600x1200); line widths scale with the image (min(W, H) / 800, at least
/// 0.75) unless --line-scale is given. Throws InputError naming the option
/// and the value for anything malformed or out of range.
/// `default_width` x `default_height` is the size without --size (a video's
/// default is smaller than a figure's).
render::Camera camera_from_args(const Args& args, int default_width = 1600, int default_height = 1200);

/// `camera` with the --fit option applied for `data` over `scene` (see
/// write_figure): "scene" and "bounds" set Camera::fit; "content" leaves it
/// unset (the renderer fits what it draws). Validated (InputError).
render::Camera fit_camera(const Args& args, render::Camera camera, const datasets::Problem& problem,
                          const geometry::Scene& scene, const render::PlanningFigureData& data);

/// The figure style those options describe.
render::FigureStyle style_from_args(const Args& args);

/// Parses and checks every figure option without drawing (call before
/// loading anything, so bad options fail fast). Throws InputError.
void check_figure_options(const Args& args);

/// Checks that `out` names a .png file in an existing directory (before any
/// work, so a bad output path fails fast). Throws InputError naming `option`.
void check_png_output(const std::string& out, const std::string& option);

/// Draws `data` (start, goal, path, tree) over `problem`'s `scene` as the
/// figure options in `args` say, and writes the PNG to `out` atomically (no
/// partial file on failure). --fit: "content" fits everything drawn; "scene"
/// fits the obstacles and the robot at start and goal only, so every figure
/// of one problem (e.g. RRRT's tree beside RRT's) gets the same camera;
/// "bounds" fits the problem's volume. Returns the camera used.
render::Camera write_figure(const Args& args, const datasets::Problem& problem, const geometry::Scene& scene,
                            const render::PlanningFigureData& data, const std::string& out);

/// The same figure as an image, not written (the Python module's render());
/// `camera_out` (may be null) receives the camera used.
render::Image draw_figure(const Args& args, const datasets::Problem& problem, const geometry::Scene& scene,
                          const render::PlanningFigureData& data, render::Camera* camera_out = nullptr);

}  // namespace rrrt::app

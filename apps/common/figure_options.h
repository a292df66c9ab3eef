#pragma once
// The figure options `rrrt render` declares, shared with commands that draw
// figures too (`rrrt plan --render`) and with the Python module's render().
#include "common/args.h"

#include "datasets/problem_file.h"
#include "geometry/scene.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/planning_figure.h"

#include <optional>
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

/// The world up axis --up names (x, y or z; default z). Throws InputError.
Eigen::Vector3d up_from_args(const Args& args);

/// What a command draws: the problem's start and goal, the --path and
/// --tree files given (read, with a warning on stderr, prefixed by
/// `command`, for poses outside the problem's bounds: drawn anyway), and
/// --robot-at when the command has it. Throws InputError for a bad file.
render::PlanningFigureData figure_data_from_args(const Args& args, const datasets::Problem& problem,
                                                 const std::string& cfg, const std::string& command);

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

/// The box around everything a figure of `data` draws in `style` and the
/// robot's bounding box at each of `robot_poses` (a moving robot's sweep):
/// what a camera fits when the content changes from frame to frame. None
/// when there is nothing at all.
std::optional<geometry::Bounds3> figure_content_box(const geometry::Scene& scene,
                                                    const render::PlanningFigureData& data,
                                                    const render::FigureStyle& style,
                                                    const std::vector<geometry::Pose>& robot_poses);

/// The same figure as an image, not written (the Python module's render());
/// `camera_out` (may be null) receives the camera used.
render::Image draw_figure(const Args& args, const datasets::Problem& problem, const geometry::Scene& scene,
                          const render::PlanningFigureData& data, render::Camera* camera_out = nullptr);

}  // namespace rrrt::app

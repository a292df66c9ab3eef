#pragma once
// The figure options `rrrt render` declares, shared with commands that draw
// figures too (`rrrt plan --render`).
#include "rrrt/command.h"

#include "render/camera.h"
#include "render/planning_figure.h"

#include <vector>

namespace rrrt::app {

/// --size, --azimuth, --elevation, --zoom, --look-at, --up, --ortho, --fov,
/// --supersample, --transparent, --translucent, --ghosts, --color-by,
/// --frame-size, --no-frames, --no-outline, --line-scale, with their help
/// (defaults and units).
std::vector<OptionSpec> figure_option_specs();

/// The camera those options describe. --size WxH: each 1..16384 (default
/// 1600x1200); line widths scale with the image (min(W, H) / 800, at least
/// 0.75) unless --line-scale is given. Throws InputError naming the option
/// and the value for anything malformed or out of range.
render::Camera camera_from_args(const Args& args);

/// The figure style those options describe.
render::FigureStyle style_from_args(const Args& args);

}  // namespace rrrt::app

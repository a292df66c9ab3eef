#include "common/figure_options.h"

#include "datasets/path_file.h"
#include "geometry/input_error.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/tree_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

namespace rrrt::app {

std::vector<OptionSpec> figure_option_specs() {
  const std::string max = std::to_string(render::max_image_size);
  return {
      {"--size", 1, "WxH", "image size in pixels, each 1 to " + max + " (default 1600x1200)"},
      {"--azimuth", 1, "DEG", "camera azimuth about the up axis, degrees (default 35)"},
      {"--elevation", 1, "DEG", "camera elevation above the horizon, degrees, -90 to 90 (default 25)"},
      {"--zoom", 1, "Z", "magnification about the image centre after fitting, 0.01 to 100 (default 1)"},
      {"--look-at", 3, "x y z", "point at the image centre, world frame (default: the centre of the content)"},
      {"--up", 1, "x|y|z", "world up axis (default z; OMPL.app scenes are y-up)"},
      {"--fit", 1, "content|scene|bounds",
       "camera fit: everything drawn; obstacles and robot at start and goal (the same camera for every figure of a "
       "problem); or the problem's volume (default content)"},
      {"--ortho", 0, "", "orthographic projection (default perspective)"},
      {"--fov", 1, "DEG", "vertical field of view for perspective, 1 to 120 degrees (default 30)"},
      {"--supersample", 1, "K",
       "antialiasing: K x K samples per pixel, 1 to " + std::to_string(render::max_supersample) + " (default 3)"},
      {"--transparent", 0, "", "transparent background (default white)"},
      {"--translucent", 0, "", "translucent obstacles, so the passage shows (default opaque)"},
      {"--ghosts", 1, "N", "robot copies along the path, 0 to 1000 (default 6)"},
      {"--color-by", 1, "tag|time|none",
       "tree node colours: by tag, by insertion time (viridis), or none (default tag)"},
      {"--frame-size", 1, "S", "length of the tree nodes' frame axes, world units (default 0.2 x robot radius)"},
      {"--no-frames", 0, "", "no orientation frames at tree nodes"},
      {"--no-outline", 0, "", "no feature-edge outlines on meshes"},
      {"--line-scale", 1, "F", "multiply line widths and point sizes, 0.1 to 20 (default min(W,H)/800, at least 0.75)"},
  };
}

namespace {

int parse_dimension(const std::string& token, const std::string& whole) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(token.c_str(), &end, 10);
  if (token.empty() || end != token.c_str() + token.size() || errno == ERANGE)
    throw InputError("--size: '" + whole + "' is not WxH (two whole numbers, e.g. 1600x1200)");
  if (v < 1 || v > render::max_image_size)
    throw InputError("--size: " + whole + " is out of range (expected 1 to " + std::to_string(render::max_image_size) +
                     " pixels each way)");
  return static_cast<int>(v);
}

}  // namespace

Eigen::Vector3d up_from_args(const Args& args) {
  const std::string up = args.text("--up", "z");
  if (up == "x") return Eigen::Vector3d::UnitX();
  if (up == "y") return Eigen::Vector3d::UnitY();
  if (up == "z") return Eigen::Vector3d::UnitZ();
  throw InputError("--up: '" + up + "' is not an axis (expected x, y or z)");
}

render::Camera camera_from_args(const Args& args, int default_width, int default_height) {
  render::Camera c;
  c.width = default_width;
  c.height = default_height;
  if (args.has("--size")) {
    const std::string s = args.text("--size", "");
    const auto x = s.find_first_of("xX");
    if (x == std::string::npos) throw InputError("--size: '" + s + "' is not WxH (two whole numbers, e.g. 1600x1200)");
    c.width = parse_dimension(s.substr(0, x), s);
    c.height = parse_dimension(s.substr(x + 1), s);
  }
  c.azimuth_deg = args.number("--azimuth", c.azimuth_deg);
  c.elevation_deg = args.number_in("--elevation", c.elevation_deg, -90, 90);
  c.zoom = args.number_in("--zoom", 1.0, 0.01, 100);
  if (args.has("--look-at")) {
    const auto v = args.numbers("--look-at");
    c.look_at = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  c.up = up_from_args(args);
  c.orthographic = args.has("--ortho");
  c.fov_deg = args.number_in("--fov", c.fov_deg, 1, 120);
  c.supersample = static_cast<int>(args.integer("--supersample", 3, 1, render::max_supersample));
  c.transparent_background = args.has("--transparent");
  c.line_scale = args.has("--line-scale") ? args.number_in("--line-scale", 1, 0.1, 20)
                                          : std::max(0.75, std::min(c.width, c.height) / 800.0);
  return c;
}

render::FigureStyle style_from_args(const Args& args) {
  render::FigureStyle s;
  s.translucent_obstacles = args.has("--translucent");
  s.ghosts = static_cast<int>(args.integer("--ghosts", s.ghosts, 0, 1000));
  const std::string by = args.text("--color-by", "tag");
  if (by == "tag")
    s.tree_coloring = render::TreeColoring::kTag;
  else if (by == "time")
    s.tree_coloring = render::TreeColoring::kTime;
  else if (by == "none")
    s.tree_coloring = render::TreeColoring::kUniform;
  else
    throw InputError("--color-by: '" + by + "' is not a colouring (expected tag, time or none)");
  if (args.has("--frame-size")) s.frame_size = args.number_in("--frame-size", 1, 1e-9, 1e9);
  s.node_frames = !args.has("--no-frames");
  s.outline = !args.has("--no-outline");
  return s;
}

namespace {
std::string fit_option(const Args& args) {
  const std::string fit = args.text("--fit", "content");
  if (fit != "content" && fit != "scene" && fit != "bounds")
    throw InputError("--fit: '" + fit + "' is not a fit (expected content, scene or bounds)");
  return fit;
}
}  // namespace

void check_figure_options(const Args& args) {
  render::validate_camera(camera_from_args(args));
  style_from_args(args);
  fit_option(args);
}

void check_png_output(const std::string& out, const std::string& option) {
  if (lowercase_extension(out) != ".png") throw InputError(option + ": '" + out + "' must name a .png file");
  check_output_file(out, option);
}

render::Camera fit_camera(const Args& args, render::Camera camera, const datasets::Problem& problem,
                          const geometry::Scene& scene, const render::PlanningFigureData& data) {
  const render::FigureStyle style = style_from_args(args);
  const std::string fit = fit_option(args);
  if (fit == "bounds") {
    camera.fit = problem.bounds;
  } else if (fit == "scene") {
    render::PlanningFigureData ends;
    ends.start = data.start;
    ends.goal = data.goal;
    const auto points = render::scene_points(render::planning_figure(scene.robot, scene.obstacles, ends, style));
    if (!points.empty()) {
      geometry::Bounds3 box{points.front(), points.front()};
      for (const auto& p : points) {
        box.min = box.min.cwiseMin(p);
        box.max = box.max.cwiseMax(p);
      }
      camera.fit = box;
    }
  }
  render::validate_camera(camera);
  return camera;
}

std::optional<geometry::Bounds3> figure_content_box(const geometry::Scene& scene,
                                                    const render::PlanningFigureData& data,
                                                    const render::FigureStyle& style,
                                                    const std::vector<geometry::Pose>& robot_poses) {
  std::vector<Eigen::Vector3d> points =
      render::scene_points(render::planning_figure(scene.robot, scene.obstacles, data, style));
  const geometry::Bounds3 robot = geometry::bounds_of(scene.robot);
  for (const auto& pose : robot_poses) {
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p((corner & 1) ? robot.max.x() : robot.min.x(),
                              (corner & 2) ? robot.max.y() : robot.min.y(),
                              (corner & 4) ? robot.max.z() : robot.min.z());
      points.push_back(pose.rotation * p + pose.translation);
    }
  }
  if (points.empty()) return std::nullopt;
  geometry::Bounds3 box{points.front(), points.front()};
  for (const auto& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

render::Image draw_figure(const Args& args, const datasets::Problem& problem, const geometry::Scene& scene,
                          const render::PlanningFigureData& data, render::Camera* camera_out) {
  const render::Camera camera = fit_camera(args, camera_from_args(args), problem, scene, data);
  const render::RenderScene figure = render::planning_figure(scene.robot, scene.obstacles, data, style_from_args(args));
  if (camera_out) *camera_out = camera;
  return render::render(figure, camera);
}

render::Camera write_figure(const Args& args, const datasets::Problem& problem, const geometry::Scene& scene,
                            const render::PlanningFigureData& data, const std::string& out) {
  render::Camera camera;
  render::write_png(draw_figure(args, problem, scene, data, &camera), out);
  return camera;
}

namespace {

/// Warns (stderr) about poses whose position lies outside the problem's
/// bounds: they are drawn anyway.
void warn_outside(const std::vector<geometry::Pose>& poses, const geometry::Bounds3& bounds, const std::string& what,
                  const std::string& file, const std::string& command) {
  std::size_t outside = 0, first = 0;
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!bounds.contains(poses[i].translation)) {
      if (outside++ == 0) first = i;
    }
  if (outside == 0) return;
  const auto& p = poses[first].translation;
  std::ostringstream msg;
  msg << command << ": warning: " << file << ": " << outside << " of " << poses.size() << " " << what
      << " lie outside the problem's bounds (first: " << what << " " << first << " at " << p.x() << " " << p.y() << " "
      << p.z() << "); drawn anyway\n";
  std::cerr << msg.str();
}

}  // namespace

render::PlanningFigureData figure_data_from_args(const Args& args, const datasets::Problem& problem,
                                                 const std::string& cfg, const std::string& command) {
  render::PlanningFigureData data;
  data.start = problem.start;
  data.goal = problem.goal;
  warn_outside({problem.start, problem.goal}, problem.bounds, "start/goal poses", cfg, command);
  if (args.has("--path")) {
    const std::string file = args.text("--path", "");
    data.path = datasets::read_path(file);
    warn_outside(data.path, problem.bounds, "path poses", file, command);
  }
  if (args.has("--tree")) {
    const std::string file = args.text("--tree", "");
    data.tree = render::read_tree_file(file);
    std::vector<geometry::Pose> poses;
    for (const auto& n : data.tree->nodes) poses.push_back(n.pose);
    warn_outside(poses, problem.bounds, "tree nodes", file, command);
  }
  if (args.has("--robot-at")) data.robot = pose_option(args, "--robot-at");
  return data;
}

}  // namespace rrrt::app

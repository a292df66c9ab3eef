// rrrt render: a figure of a problem, optionally with a path and a tree, to
// PNG; or, with --animate, a video of the robot moving along the path.
#include "common/animation.h"
#include "common/figure_options.h"
#include "rrrt/command.h"
#include "rrrt/progress.h"

#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/input_error.h"
#include "render/planning_figure.h"
#include "render/tree_file.h"

#include <chrono>
#include <iostream>
#include <sstream>

namespace rrrt::app {
namespace {

/// Warns (stderr) about poses whose position lies outside the problem's
/// bounds: they are drawn anyway.
void warn_outside(const std::vector<geometry::Pose>& poses, const geometry::Bounds3& bounds, const std::string& what,
                  const std::string& file) {
  std::size_t outside = 0, first = 0;
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!bounds.contains(poses[i].translation)) {
      if (outside++ == 0) first = i;
    }
  if (outside == 0) return;
  const auto& p = poses[first].translation;
  std::ostringstream msg;
  msg << "rrrt render: warning: " << file << ": " << outside << " of " << poses.size() << " " << what
      << " lie outside the problem's bounds (first: " << what << " " << first << " at " << p.x() << " " << p.y() << " "
      << p.z() << "); drawn anyway\n";
  std::cerr << msg.str();
}

/// What to draw: start, goal, and the --path, --tree and --robot-at given.
render::PlanningFigureData figure_data(const Args& args, const datasets::Problem& problem, const std::string& cfg) {
  render::PlanningFigureData data;
  data.start = problem.start;
  data.goal = problem.goal;
  warn_outside({problem.start, problem.goal}, problem.bounds, "start/goal poses", cfg);
  if (args.has("--path")) {
    const std::string file = args.text("--path", "");
    data.path = datasets::read_path(file);
    warn_outside(data.path, problem.bounds, "path poses", file);
  }
  if (args.has("--tree")) {
    const std::string file = args.text("--tree", "");
    data.tree = render::read_tree_file(file);
    std::vector<geometry::Pose> poses;
    for (const auto& n : data.tree->nodes) poses.push_back(n.pose);
    warn_outside(poses, problem.bounds, "tree nodes", file);
  }
  if (args.has("--robot-at")) data.robot = pose_option(args, "--robot-at");
  return data;
}

std::string scene_counts(const geometry::Scene& scene, const render::PlanningFigureData& data) {
  std::size_t obstacle_triangles = 0;
  for (const auto& o : scene.obstacles) obstacle_triangles += o.num_triangles();
  std::ostringstream msg;
  msg << "robot " << scene.robot.num_triangles() << " triangles, obstacles " << obstacle_triangles << " triangles";
  if (!data.path.empty()) msg << ", path " << data.path.size() << " poses";
  if (data.tree) msg << ", tree " << data.tree->nodes.size() << " nodes";
  return msg.str();
}

int animate(const Args& args, const std::string& cfg, std::chrono::steady_clock::time_point t0) {
  if (args.has("--out")) throw InputError("--out and --animate: give one (a PNG or a video)");
  const AnimationSettings settings = animation_settings(args);
  const datasets::Problem problem = datasets::read_problem(cfg);
  const geometry::Scene scene = datasets::load_scene(problem);
  const render::PlanningFigureData data = figure_data(args, problem, cfg);
  const bool quiet = args.has("--quiet");
  ProgressLine line("frames", quiet);
  const AnimationReport report = write_animation(
      args, settings, problem, scene, data, [&](std::size_t done, std::size_t total) { line.update(done, total); });
  line.finish();
  if (!quiet) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream msg;
    msg.precision(3);
    msg << "wrote " << settings.out << " (" << render::video_format_name(settings.format) << ", " << report.width << "x"
        << report.height << ", " << report.frames << " frames at " << settings.fps << " fps, "
        << scene_counts(scene, data) << ") in " << seconds << " s: " << 1000 * report.draw_seconds / report.frames
        << " ms a frame drawn, " << 1000 * report.encode_seconds / report.frames << " ms encoded\n";
    std::cout << msg.str();
  }
  return 0;
}

int run(const Args& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cfg = args.single_positional("PROBLEM.cfg");
  if (args.has("--animate")) return animate(args, cfg, t0);
  for (const char* video_only : {"--fps", "--duration", "--orbit", "--grow", "--poses-out"})
    if (args.has(video_only)) throw InputError(std::string(video_only) + " is for videos: give --animate VIDEO too");
  if (!args.has("--out")) throw InputError("missing --out IMAGE.png (or --animate VIDEO)");
  const std::string out = args.text("--out", "");
  check_png_output(out, "--out");
  // Parse every option before loading anything: bad options fail fast.
  check_figure_options(args);
  if (args.has("--robot-at")) pose_option(args, "--robot-at");

  const datasets::Problem problem = datasets::read_problem(cfg);
  const geometry::Scene scene = datasets::load_scene(problem);
  const render::PlanningFigureData data = figure_data(args, problem, cfg);
  const render::Camera camera = write_figure(args, problem, scene, data, out);

  if (!args.has("--quiet")) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream msg;
    msg.precision(3);
    msg << "wrote " << out << " (" << camera.width << "x" << camera.height << ", " << scene_counts(scene, data)
        << ") in " << seconds << " s\n";
    std::cout << msg.str();
  }
  return 0;
}

std::vector<OptionSpec> options() {
  std::vector<OptionSpec> specs = {
      {"--out", 1, "IMAGE.png", "the PNG to write (required; written atomically)"},
      {"--path", 1, "FILE", "a path to draw (OMPL .path: x y z qx qy qz qw per line)"},
      {"--tree", 1, "FILE", "a tree to draw (rrrt tree file, see render/tree_file.h)"},
      {"--robot-at", 7, "x y z qx qy qz qw", "the robot at one more pose, opaque sky blue (as a video frame draws it)"},
  };
  for (auto& s : figure_option_specs()) specs.push_back(std::move(s));
  for (auto& s : animation_option_specs()) specs.push_back(std::move(s));
  specs.push_back(quiet_option());
  return specs;
}

const CommandRegistrar reg({"render",
                            "draw a problem, a path and a tree to a PNG or a video (offscreen, no display needed)",
                            "PROBLEM.cfg --out IMAGE.png | --animate VIDEO [--path FILE] [--tree FILE] [options]",
                            options(), run});

}  // namespace
}  // namespace rrrt::app

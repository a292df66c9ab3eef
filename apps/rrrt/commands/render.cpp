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
#include <iomanip>
#include <iostream>
#include <sstream>

namespace rrrt::app {
namespace {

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
  if (args.has("--robot-at")) throw InputError("--robot-at is for a still (--out): a video moves the robot itself");
  const AnimationSettings settings = animation_settings(args);
  const datasets::Problem problem = datasets::read_problem(cfg);
  const geometry::Scene scene = datasets::load_scene(problem);
  const render::PlanningFigureData data = figure_data_from_args(args, problem, cfg, "rrrt render");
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
        << scene_counts(scene, data) << ") in " << seconds << " s: " << std::fixed << std::setprecision(1)
        << 1000 * report.draw_seconds / report.frames << " ms a frame drawn, "
        << 1000 * report.encode_seconds / report.frames << " ms encoded\n";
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
  const render::PlanningFigureData data = figure_data_from_args(args, problem, cfg, "rrrt render");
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

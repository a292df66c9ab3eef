#include "common/animation.h"

#include "common/figure_options.h"

#include "datasets/path_file.h"
#include "geometry/disp.h"
#include "geometry/input_error.h"
#include "render/animation.h"
#include "render/renderer.h"

#include <chrono>
#include <cmath>
#include <optional>

namespace rrrt::app {

std::vector<OptionSpec> animation_option_specs() {
  return {
      {"--animate", 1, "VIDEO",
       "write a video instead of a PNG: .mp4 (H.264), .webm (VP9) or .gif (written atomically)"},
      {"--fps", 1, "N", "video frames per second, 1 to 120 (default 30)"},
      {"--duration", 1, "S", "video length, seconds, 0.1 to 3600 (default 10)"},
      {"--orbit", 1, "DEG", "turn the camera by DEG degrees about the up axis over the video (default 0)"},
      {"--grow", 0, "", "replay the tree's growth by insertion time first (half the video), then move the robot"},
      {"--poses-out", 1, "FILE", "write the moving robot's pose in every frame as a .path file (one line a frame)"},
  };
}

AnimationSettings animation_settings(const Args& args) {
  AnimationSettings s;
  s.out = args.text("--animate", "");
  s.format = render::video_format_for(s.out, "--animate");
  check_output_file(s.out, "--animate");
  s.fps = static_cast<int>(args.integer("--fps", 30, 1, 120));
  s.duration = args.number_in("--duration", 10.0, 0.1, 3600);
  s.frames = std::max(1, static_cast<int>(std::lround(s.fps * s.duration)));
  s.orbit_deg = args.number_in("--orbit", 0.0, -3600, 3600);
  s.grow = args.has("--grow");
  if (args.has("--poses-out")) {
    s.poses_out = args.text("--poses-out", "");
    check_output_file(s.poses_out, "--poses-out");
  }
  check_figure_options(args);
  const render::Camera camera = camera_from_args(args, 1280, 720);
  render::validate_video_request({s.out, s.format, camera.width, camera.height, s.fps});
  return s;
}

std::vector<double> cumulative_disp(const geometry::TriangleMesh& robot, const std::vector<geometry::Pose>& path) {
  std::vector<double> out;
  if (path.empty()) return out;
  const geometry::DispMetric disp(robot);
  out.push_back(0.0);
  for (std::size_t i = 1; i < path.size(); ++i) out.push_back(out.back() + disp.distance(path[i - 1], path[i]));
  return out;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

AnimationReport write_animation(const Args& args, const AnimationSettings& settings, const datasets::Problem& problem,
                                const geometry::Scene& scene, const render::PlanningFigureData& data,
                                const std::function<void(std::size_t, std::size_t)>& progress) {
  const bool can_grow = settings.grow && data.tree && !data.tree->nodes.empty();
  if (data.path.empty() && !can_grow)
    throw InputError("--animate: nothing moves: give --path FILE (the motion), or --tree FILE with --grow");
  render::FigureStyle style = style_from_args(args);
  if (!args.has("--ghosts")) style.ghosts = 0;
  const auto frames = render::animation_frames(data.path, cumulative_disp(scene.robot, data.path), data.tree,
                                               {settings.frames, settings.grow});
  render::Camera camera = fit_camera(args, camera_from_args(args, 1280, 720), problem, scene, data);
  if (!camera.fit) {
    std::vector<geometry::Pose> sweep;
    for (const auto& f : frames)
      if (f.robot) sweep.push_back(*f.robot);
    camera.fit = figure_content_box(scene, data, style, sweep);
  }

  render::VideoEncoder encoder({settings.out, settings.format, camera.width, camera.height, settings.fps});
  AnimationReport report;
  report.width = camera.width;
  report.height = camera.height;
  const render::FigureMeshes meshes = render::share_meshes(scene.robot, scene.obstacles);
  const auto t0 = std::chrono::steady_clock::now();
  render::render_sequence(
      frames.size(),
      [&](std::size_t i, render::RenderScene& figure, render::Camera& view) {
        const render::AnimationFrame& f = frames[i];
        render::PlanningFigureData frame;
        frame.start = data.start;
        frame.goal = data.goal;
        if (f.show_path) frame.path = data.path;
        frame.robot = f.robot;
        if (data.tree) frame.tree = render::tree_prefix(*data.tree, f.tree_nodes);
        figure = render::planning_figure(meshes, frame, style);
        view = camera;
        view.azimuth_deg += settings.orbit_deg * f.progress;
      },
      [&](std::size_t i, const render::Image& image) {
        const auto t1 = std::chrono::steady_clock::now();
        encoder.add_frame(image);
        report.encode_seconds += seconds_since(t1);
        if (progress) progress(i + 1, frames.size());
      });
  const auto t2 = std::chrono::steady_clock::now();
  encoder.finish();
  report.encode_seconds += seconds_since(t2);
  report.draw_seconds = seconds_since(t0) - report.encode_seconds;
  report.frames = static_cast<int>(frames.size());
  if (!settings.poses_out.empty()) {
    // The robot waits at the start while the tree grows.
    const geometry::Pose rest = data.start ? *data.start : data.path.empty() ? geometry::Pose() : data.path.front();
    std::vector<geometry::Pose> poses;
    for (const auto& f : frames) poses.push_back(f.robot.value_or(rest));
    datasets::write_path(poses, settings.poses_out);
  }
  return report;
}

}  // namespace rrrt::app

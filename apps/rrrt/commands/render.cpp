// rrrt render: a figure of a problem, optionally with a path and a tree, to PNG.
#include "common/figure_options.h"
#include "rrrt/command.h"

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

int run(const Args& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cfg = args.single_positional("PROBLEM.cfg");
  if (!args.has("--out")) throw InputError("missing --out IMAGE.png");
  const std::string out = args.text("--out", "");
  check_png_output(out, "--out");
  // Parse every option before loading anything: bad options fail fast.
  check_figure_options(args);

  const datasets::Problem problem = datasets::read_problem(cfg);
  const geometry::Scene scene = datasets::load_scene(problem);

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

  const render::Camera camera = write_figure(args, problem, scene, data, out);

  if (!args.has("--quiet")) {
    std::size_t obstacle_triangles = 0;
    for (const auto& o : scene.obstacles) obstacle_triangles += o.num_triangles();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream msg;
    msg.precision(3);
    msg << "wrote " << out << " (" << camera.width << "x" << camera.height << ", robot " << scene.robot.num_triangles()
        << " triangles, obstacles " << obstacle_triangles << " triangles";
    if (!data.path.empty()) msg << ", path " << data.path.size() << " poses";
    if (data.tree) msg << ", tree " << data.tree->nodes.size() << " nodes";
    msg << ") in " << seconds << " s\n";
    std::cout << msg.str();
  }
  return 0;
}

std::vector<OptionSpec> options() {
  std::vector<OptionSpec> specs = {
      {"--out", 1, "IMAGE.png", "the PNG to write (required; written atomically)"},
      {"--path", 1, "FILE", "a path to draw (OMPL .path: x y z qx qy qz qw per line)"},
      {"--tree", 1, "FILE", "a tree to draw (rrrt tree file, see render/tree_file.h)"},
  };
  for (auto& s : figure_option_specs()) specs.push_back(std::move(s));
  specs.push_back(quiet_option());
  return specs;
}

const CommandRegistrar reg({"render", "draw a problem, a path and a tree to a PNG (offscreen, no display needed)",
                            "PROBLEM.cfg --out IMAGE.png [--path FILE] [--tree FILE] [options]", options(), run});

}  // namespace
}  // namespace rrrt::app

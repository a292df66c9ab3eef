// rrrt view: a problem, a path and a tree as one self-contained HTML page
// (three.js inlined): orbit and zoom with the mouse, the path under a slider.
#include "common/figure_options.h"
#include "common/scene_viewer.h"
#include "rrrt/command.h"

#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/input_error.h"

#include <chrono>
#include <iostream>
#include <sstream>

namespace rrrt::app {
namespace {

void check_html_output(const std::string& out) {
  const std::string ext = lowercase_extension(out);
  if (ext != ".html" && ext != ".htm") throw InputError("--out: '" + out + "' must name a .html file");
  check_output_file(out, "--out");
}

ViewerOptions viewer_options(const Args& args) {
  ViewerOptions v;
  v.up = up_from_args(args);
  v.azimuth_deg = args.number("--azimuth", v.azimuth_deg);
  v.elevation_deg = args.number_in("--elevation", v.elevation_deg, -90, 90);
  v.fov_deg = args.number_in("--fov", v.fov_deg, 1, 120);
  v.play_seconds = args.number_in("--play-seconds", v.play_seconds, 0.1, 3600);
  v.translucent = args.has("--translucent");
  return v;
}

int run(const Args& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cfg = args.single_positional("PROBLEM.cfg");
  if (!args.has("--out")) throw InputError("missing --out PAGE.html");
  const std::string out = args.text("--out", "");
  check_html_output(out);
  const ViewerOptions options = viewer_options(args);

  const datasets::Problem problem = datasets::read_problem(cfg);
  const geometry::Scene scene = datasets::load_scene(problem);
  const render::PlanningFigureData data = figure_data_from_args(args, problem, cfg, "rrrt view");
  const std::string html = scene_viewer_html(problem, scene, data, options);
  write_scene_viewer(html, out);

  if (!args.has("--quiet")) {
    std::size_t triangles = scene.robot.num_triangles();
    for (const auto& o : scene.obstacles) triangles += o.num_triangles();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream msg;
    msg.precision(3);
    msg << "wrote " << out << " (" << html.size() / 1024 << " KiB, " << triangles << " triangles";
    if (!data.path.empty()) msg << ", path " << data.path.size() << " poses";
    if (data.tree) msg << ", tree " << data.tree->nodes.size() << " nodes";
    msg << ") in " << seconds << " s\n";
    std::cout << msg.str();
  }
  return 0;
}

const CommandRegistrar reg(
    {"view",
     "write a problem, a path and a tree as one self-contained 3D HTML page (three.js inlined, opens offline)",
     "PROBLEM.cfg --out PAGE.html [--path FILE] [--tree FILE] [options]",
     {
         {"--out", 1, "PAGE.html", "the page to write (required; written atomically)"},
         {"--path", 1, "FILE", "a path to play under the slider (OMPL .path)"},
         {"--tree", 1, "FILE", "a tree to draw (rrrt tree file)"},
         {"--up", 1, "x|y|z", "world up axis (default z; OMPL.app scenes are y-up)"},
         {"--azimuth", 1, "DEG", "initial camera azimuth about the up axis, degrees (default 35)"},
         {"--elevation", 1, "DEG", "initial camera elevation, degrees, -90 to 90 (default 25)"},
         {"--fov", 1, "DEG", "vertical field of view, 1 to 120 degrees (default 30)"},
         {"--play-seconds", 1, "S", "the play button runs the path in S seconds, 0.1 to 3600 (default 10)"},
         {"--translucent", 0, "", "see-through obstacles when the page opens (a checkbox toggles them)"},
         quiet_option(),
     },
     run});

}  // namespace
}  // namespace rrrt::app

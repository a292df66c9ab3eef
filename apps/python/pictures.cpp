// Moving pictures from Python: videos (rrrt.render(animate=...)) and the
// self-contained 3D page (rrrt.view), through the code `rrrt render
// --animate` and `rrrt view` run (apps/common/).
#include "apps/python/bindings.h"

#include "common/animation.h"
#include "common/figure_options.h"
#include "common/scene_viewer.h"
#include "geometry/input_error.h"

#include <pybind11/stl.h>

#include <optional>
#include <string>

namespace rrrt::python {

py::object animate_figure(const Problem& p, const py::handle& path, const py::handle& tree, const std::string& video,
                          const py::kwargs& options) {
  std::vector<app::OptionSpec> specs = app::figure_option_specs();
  for (auto& s : app::animation_option_specs()) specs.push_back(std::move(s));
  py::kwargs with_video = options;
  with_video["animate"] = video;
  const app::Args args = figure_args(with_video, specs);
  const app::AnimationSettings settings = app::animation_settings(args);
  const render::PlanningFigureData data = figure_data(p, path, tree);
  app::AnimationReport report;
  {
    py::gil_scoped_release release;
    report = app::write_animation(args, settings, p.problem, p.scene->scene(), data);
  }
  return py::dict(py::arg("out") = settings.out, py::arg("frames") = report.frames, py::arg("width") = report.width,
                  py::arg("height") = report.height, py::arg("fps") = settings.fps,
                  py::arg("draw_seconds") = report.draw_seconds, py::arg("encode_seconds") = report.encode_seconds);
}

namespace {

/// A page rrrt.view made: its HTML, shown inline by Jupyter (_repr_html_).
struct ViewerPage {
  std::string html;
  int height = 480;  ///< pixels of the inline frame in a notebook

  /// An iframe whose srcdoc is the page (escaped for the attribute).
  std::string repr_html() const {
    std::string escaped;
    escaped.reserve(html.size() + html.size() / 16);
    for (const char c : html) {
      if (c == '&')
        escaped += "&amp;";
      else if (c == '"')
        escaped += "&quot;";
      else
        escaped += c;
    }
    return "<iframe srcdoc=\"" + escaped + "\" style=\"width: 100%; height: " + std::to_string(height) +
           "px; border: 0\"></iframe>";
  }
};

ViewerPage view(const Problem& p, const py::handle& path, const py::handle& tree, const std::optional<std::string>& out,
                const std::string& up, double azimuth, double elevation, double fov, double play_seconds, int height,
                bool translucent) {
  app::ViewerOptions options;
  if (up == "x")
    options.up = Eigen::Vector3d::UnitX();
  else if (up == "y")
    options.up = Eigen::Vector3d::UnitY();
  else if (up != "z")
    throw InputError("up: '" + up + "' is not an axis (expected x, y or z)");
  for (const auto& [name, value, lo, hi] :
       {std::tuple<const char*, double, double, double>{"elevation", elevation, -90, 90},
        {"azimuth", azimuth, -1e6, 1e6},
        {"fov", fov, 1, 120},
        {"play_seconds", play_seconds, 0.1, 3600}})
    if (!(value >= lo && value <= hi))
      throw InputError(std::string(name) + ": " + std::to_string(value) + " is out of range (expected " +
                       std::to_string(lo) + " to " + std::to_string(hi) + ")");
  if (height < 100 || height > 4000) throw InputError("height: expected 100 to 4000 pixels");
  options.azimuth_deg = azimuth;
  options.elevation_deg = elevation;
  options.fov_deg = fov;
  options.play_seconds = play_seconds;
  options.translucent = translucent;
  if (out) app::check_output_file(*out, "out");
  const render::PlanningFigureData data = figure_data(p, path, tree);
  ViewerPage page;
  page.height = height;
  page.html = app::scene_viewer_html(p.problem, p.scene->scene(), data, options);
  if (out) app::write_scene_viewer(page.html, *out);
  return page;
}

}  // namespace

void bind_pictures(py::module_& m) {
  py::class_<ViewerPage>(m, "ViewerPage", "A self-contained 3D page of a problem (rrrt.view); Jupyter shows it inline.")
      .def_readonly("html", &ViewerPage::html, "the whole page (three.js inlined: it opens offline)")
      .def_readwrite("height", &ViewerPage::height, "pixels of the frame it is shown in inline")
      .def("_repr_html_", &ViewerPage::repr_html)
      .def(
          "save", [](const ViewerPage& page, const std::string& file) { app::write_scene_viewer(page.html, file); },
          py::arg("file"), "Writes the page to FILE (.html), atomically.");
  m.def(
      "view", &view, py::arg("problem"), py::arg("path") = py::none(), py::arg("tree") = py::none(),
      py::arg("out") = py::none(), py::arg("up") = "z", py::arg("azimuth") = 35.0, py::arg("elevation") = 25.0,
      py::arg("fov") = 30.0, py::arg("play_seconds") = 10.0, py::arg("height") = 480, py::arg("translucent") = false,
      R"doc(view(problem, path=None, tree=None, out=None, up="z", azimuth=35, elevation=25, fov=30, play_seconds=10, height=480, translucent=False)

The page `rrrt view` writes: the obstacles, the robot at start and goal, a
path (an (N, 7) array, a .path file or a PlanResult) under a slider and a
play button, a tree (a PlanResult or a tree file); orbit and zoom with the
mouse. Returns a ViewerPage (its html; shown inline in Jupyter, in an
iframe `height` pixels high); out="FILE.html" also writes it. up is the
world up axis (OMPL.app scenes are y-up); translucent=True opens it with
the obstacles see-through.)doc");
}

}  // namespace rrrt::python

// Whole tasks from Python: the discrete path check, certification, planning,
// figures and the validation of FCL, each through the code the rrrt program
// runs (planning/, apps/common/).
#include "apps/python/bindings.h"

#include "common/backend_validation.h"
#include "common/figure_options.h"
#include "common/plan_run.h"
#include "datasets/degenerate_suite.h"
#include "geometry/input_error.h"
#include "planning/certification/path_check.h"
#include "render/image.h"
#include "render/tree_file.h"

#include <pybind11/stl.h>

#include <cmath>
#include <optional>

namespace rrrt::python {
namespace {

using geometry::Pose;

py::dict check_path(Problem& p, const py::handle& path_arg, const std::string& backend_name,
                    std::optional<double> resolution) {
  const std::vector<Pose> path = path_from_object(path_arg, "path");
  const double step = resolution.value_or(planning::default_check_resolution(p.problem.bounds));
  if (!(step >= 1e-9) || !std::isfinite(step))
    throw InputError("resolution: expected a finite robot-point displacement >= 1e-09 (scene units)");
  const Backend b = p.scene->backend(backend_name);
  planning::DiscretePathCheck c;
  {
    py::gil_scoped_release release;
    c = planning::check_path_discrete(*b.backend, p.problem.bounds, path, planning::robot_radius(b.scene->robot), step);
  }
  py::list poses, segments;
  for (const auto& hit : c.colliding_poses)
    poses.append(
        py::dict(py::arg("index") = hit.index, py::arg("description") = planning::describe_collision(hit.result)));
  for (const auto& hit : c.colliding_segments)
    segments.append(py::dict(py::arg("segment") = hit.segment, py::arg("t") = hit.t,
                             py::arg("description") = planning::describe_collision(hit.result)));
  py::dict d;
  d["free"] = c.free();
  d["poses"] = c.poses;
  d["segments"] = c.segments;
  d["resolution"] = c.resolution;
  d["interpolated"] = c.interpolated;
  d["colliding_poses"] = poses;
  d["colliding_segments"] = segments;
  d["out_of_bounds"] = c.out_of_bounds;
  d["backend"] = b.backend->name();
  return d;
}

py::dict certify(Problem& p, const py::handle& path_arg) {
  const std::vector<Pose> path = path_from_object(path_arg, "path");
  const Backend certifier = p.scene->backend("cgal");
  planning::PlannerStatistics stats;
  planning::PathCertification c;
  {
    py::gil_scoped_release release;
    c = app::certify_problem_path(p.problem, *certifier.scene, *certifier.backend, path, stats);
  }
  py::dict d;
  d["certified"] = c.certified;
  d["verdict"] = c.verdict();
  d["segments"] = c.segments;
  d["certified_segments"] = c.certified_segments;
  d["clearance_queries"] = stats.clearance_count;
  const bool failed = !c.certified && c.segments > 0;
  d["outcome"] = c.certified                                                                  ? "certified"
                 : (failed && c.failure.outcome == planning::CertificationOutcome::Collision) ? "collision"
                                                                                              : "not certified";
  d["segment"] = failed ? py::object(py::int_(c.first_failure)) : py::none();
  d["s"] = failed ? py::object(py::float_(c.failure.s)) : py::none();
  d["pose"] = failed ? py::object(pose_to_array(c.failure_pose)) : py::none();
  d["reason"] = failed ? c.failure.reason : std::string();
  return d;
}

/// A finished planning run.
struct PlanResult {
  planning::PlannerResult result;
  std::string stats_json;
  std::string summary;
};

std::string param_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  return py::str(value).cast<std::string>();
}

PlanResult plan(Problem& p, const std::string& planner, std::uint64_t seed, std::optional<double> time_limit,
                const std::optional<py::dict>& params, const std::string& backend,
                std::optional<std::uint64_t> max_iterations, std::optional<double> memory_limit) {
  app::PlanRequest request;
  request.planner = planner;
  request.seed = seed;
  request.backend = backend;
  if (time_limit && !(*time_limit > 0 && std::isfinite(*time_limit)))
    throw InputError("time_limit: " + param_text(py::float_(*time_limit)) + " is not a positive number of seconds");
  if (memory_limit && !(*memory_limit > 0 && std::isfinite(*memory_limit)))
    throw InputError("memory_limit: " + param_text(py::float_(*memory_limit)) + " is not a positive number of MB");
  if (max_iterations && *max_iterations < 1) throw InputError("max_iterations: expected a whole number >= 1");
  request.time_limit = time_limit;
  request.memory_limit_mb = memory_limit;
  request.max_iterations = max_iterations;
  if (params)
    for (const auto& [key, value] : *params) request.params.emplace_back(param_text(key), param_text(value));
  PlanResult out;
  {
    py::gil_scoped_release release;
    app::PlanRun run(p.problem, p.scene->scene(), request);
    run.solve();
    out.result = run.result();
    out.stats_json = run.stats_json();
    out.summary = run.summary();
  }
  return out;
}

py::dict tree_dict(const planning::PlannerResult& r) {
  std::vector<Pose> poses;
  poses.reserve(r.tree.size());
  const auto n = static_cast<py::ssize_t>(r.tree.size());
  py::array_t<std::int64_t> parent(n);
  py::array_t<double> time(n);
  py::array_t<bool> pruned(n);
  py::list tags;
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& v = r.tree[static_cast<std::size_t>(i)];
    poses.push_back(v.pose);
    parent.mutable_data()[i] = v.parent;
    time.mutable_data()[i] = v.time;
    pruned.mutable_data()[i] = v.pruned;
    tags.append(planning::to_string(v.tag));
  }
  py::dict d;
  d["poses"] = poses_to_array(poses);
  d["parent"] = parent;
  d["tag"] = py::module_::import("numpy").attr("array")(tags, "U11");
  d["time"] = time;
  d["pruned"] = pruned;
  return d;
}

}  // namespace

render::PlanningFigureData figure_data(const Problem& p, const py::handle& path, const py::handle& tree) {
  render::PlanningFigureData data;
  data.start = p.problem.start;
  data.goal = p.problem.goal;
  if (!path.is_none()) {
    if (py::isinstance<PlanResult>(path))
      data.path = path.cast<const PlanResult&>().result.path;
    else
      data.path = path_from_object(path, "path");
  }
  if (!tree.is_none()) {
    if (py::isinstance<PlanResult>(tree))
      data.tree = app::tree_drawing(tree.cast<const PlanResult&>().result);
    else if (py::isinstance<py::str>(tree))
      data.tree = render::read_tree_file(tree.cast<std::string>());
    else
      throw InputError("tree: expected a PlanResult or the name of a tree file");
  }
  return data;
}

// Keyword options as the CLI's figure options: size="800x600" or (800, 600)
// is --size 800x600, translucent=True is --translucent (False: left out),
// look_at=(x, y, z) is --look-at x y z; the CLI's parser checks them all.
app::Args figure_args(const py::kwargs& options, const std::vector<app::OptionSpec>& specs) {
  std::vector<std::string> tokens;
  for (const auto& [key, value] : options) {
    std::string name = "--" + key.cast<std::string>();
    for (auto& c : name)
      if (c == '_') c = '-';
    if (py::isinstance<py::bool_>(value)) {
      if (value.cast<bool>()) tokens.push_back(name);
      continue;
    }
    if (value.is_none()) continue;
    tokens.push_back(name);
    if (py::isinstance<py::str>(value) || !py::isinstance<py::sequence>(value)) {
      tokens.push_back(param_text(value));
      continue;
    }
    const auto items = value.cast<py::sequence>();
    if (name == "--size" && items.size() == 2) {
      tokens.push_back(param_text(items[0]) + "x" + param_text(items[1]));
      continue;
    }
    for (const auto& item : items) tokens.push_back(param_text(item));
  }
  return app::Args("render", specs, tokens);
}

namespace {

py::object render_figure(const Problem& p, const py::handle& path, const py::handle& tree,
                         const std::optional<std::string>& out, const std::optional<std::string>& animate,
                         const py::kwargs& options) {
  if (animate) {
    if (out) throw InputError("out and animate: give one (a PNG or a video)");
    return animate_figure(p, path, tree, *animate, options);
  }
  const app::Args args = figure_args(options, app::figure_option_specs());
  if (out) app::check_png_output(*out, "out");
  app::check_figure_options(args);
  const render::PlanningFigureData data = figure_data(p, path, tree);
  render::Image image;
  {
    py::gil_scoped_release release;
    image = app::draw_figure(args, p.problem, p.scene->scene(), data);
    if (out) render::write_png(image, *out);
  }
  py::array_t<std::uint8_t> pixels(
      {static_cast<py::ssize_t>(image.height), static_cast<py::ssize_t>(image.width), static_cast<py::ssize_t>(4)});
  std::copy(image.rgba.begin(), image.rgba.end(), pixels.mutable_data());
  return pixels;
}

py::dict counts_dict(const validation::ValidationCounts& c) {
  return py::dict(py::arg("poses") = c.poses, py::arg("exact_collisions") = c.exact_collisions,
                  py::arg("agree") = c.agree, py::arg("false_positive") = c.false_positive,
                  py::arg("false_negative") = c.false_negative);
}

/// One backend's disagreements as numpy arrays (keys "exact", NAME, "exact_distance", NAME + "_distance").
py::dict disagreements_dict(const validation::ApproximateReport& r) {
  std::vector<Pose> poses;
  py::list sets, exact_answers, answers, exact_distances, distances;
  py::list index;
  for (const auto& d : r.disagreements) {
    poses.push_back(d.pose);
    sets.append(d.set);
    index.append(d.index);
    exact_answers.append(d.exact);
    answers.append(d.approximate);
    exact_distances.append(d.exact_distance);
    distances.append(d.approximate_distance);
  }
  const auto np = py::module_::import("numpy");
  py::dict out;
  out["poses"] = poses_to_array(poses);
  out["set"] = sets;
  out["index"] = np.attr("array")(index, "int64");
  out["exact"] = np.attr("array")(exact_answers, "bool");
  out[py::str(r.name)] = np.attr("array")(answers, "bool");
  out["exact_distance"] = np.attr("array")(exact_distances, "float64");
  out[py::str(r.name + "_distance")] = np.attr("array")(distances, "float64");
  return out;
}

/// One backend's figures: counts, disagreements, collision time, and the
/// distance and clearance times with the distance error where it answers distance.
py::dict report_dict(const validation::BackendValidation& v, const validation::ApproximateReport& r) {
  py::dict times;
  for (const auto& [set, t] : r.times) {
    py::dict entry;
    entry["poses"] = t.n;
    entry["cgal_distance_s"] = t.exact_distance;
    entry[py::str(r.name + "_distance_s")] = t.approximate_distance;
    entry["cgal_clearance_s"] = t.exact_clearance;
    entry[py::str(r.name + "_collision_s")] = t.approximate_collision;
    entry["max_distance_error"] = t.max_distance_error;
    entry["mean_distance_error"] = t.n ? t.sum_distance_error / static_cast<double>(t.n) : 0.0;
    times[py::str(set)] = entry;
  }
  py::dict d;
  d["uniform"] = counts_dict(r.uniform);
  d["near_contact"] = counts_dict(r.near_contact);
  d["all"] = counts_dict(r.all);
  d["disagreements"] = disagreements_dict(r);
  py::dict collision_time;
  collision_time["cgal"] = v.exact_collision_time;
  collision_time[py::str(r.name)] = r.collision_time;
  d["collision_time_s"] = collision_time;
  d["times"] = times;
  d["distance"] = r.has_distance;
  return d;
}

py::dict validate(Problem& p, std::size_t samples, std::uint64_t seed, const std::vector<std::string>& backends) {
  if (samples < 1 || samples > 100000000) throw InputError("samples: expected 1 to 1e+08 poses");
  std::string list;
  for (const auto& b : backends) list += (list.empty() ? "" : ",") + b;
  const auto names = validation::approximate_backend_list(list, "backends");
  const Backend exact = p.scene->backend("cgal");
  std::vector<Backend> held;
  std::vector<const geometry::CollisionBackend*> approximate;
  for (const auto& name : names) held.push_back(p.scene->backend(name));
  for (const auto& b : held) approximate.push_back(b.backend.get());
  validation::BackendValidation v;
  {
    py::gil_scoped_release release;
    v = validation::validate_backends(*exact.backend, approximate, p.problem.bounds, p.problem.start, samples, seed);
  }
  // The first backend's figures at the top level (what a one-backend
  // validation has always returned), every backend's under "backends".
  py::dict d = report_dict(v, v.first());
  py::dict each;
  for (const auto& r : v.backends) each[py::str(r.name)] = report_dict(v, r);
  d["seed"] = seed;
  d["backends"] = each;
  d["clearance_tolerance"] = v.tolerance;
  return d;
}

py::list validate_suite(const std::vector<std::string>& backends) {
  std::string list;
  for (const auto& b : backends) list += (list.empty() ? "" : ",") + b;
  const auto names = validation::approximate_backend_list(list, "backends");
  const auto cases = datasets::degenerate_suite();
  std::vector<validation::SuiteRow> rows;
  {
    py::gil_scoped_release release;
    rows = validation::validate_suite(cases, names);
  }
  py::list out;
  for (const auto& r : rows) {
    py::dict row(py::arg("case") = r.c->name, py::arg("category") = r.c->category,
                 py::arg("truth") = r.c->truth.in_collision,
                 py::arg("truth_distance") = std::sqrt(r.c->truth.squared_distance), py::arg("cgal") = r.exact.collide,
                 py::arg("cgal_distance") = r.exact.distance);
    for (std::size_t k = 0; k < names.size(); ++k) {
      row[py::str(names[k])] = r.approximate[k].collide;
      row[py::str(names[k] + "_distance")] = r.approximate[k].distance;
    }
    out.append(row);
  }
  return out;
}

/// The discrete path check and certification.
void bind_path_checks(py::module_& m) {
  m.def("check_path", &check_path, py::arg("problem"), py::arg("path"), py::arg("backend") = "cgal",
        py::arg("resolution") = py::none(),
        R"doc(The discrete check of `rrrt check --path`: every pose of `path` (an
(N, 7) array or a .path file) and poses along every segment so that no
robot point moves more than `resolution` (scene units; default 1% of the
volume's diagonal) between checks; each segment stops at its first hit. Not
a proof (see certify). Returns a dict: free, poses, segments, resolution,
interpolated, colliding_poses [{index, description}], colliding_segments
[{segment, t, description}], out_of_bounds (pose indices), backend.)doc");
  m.def("certify", &certify, py::arg("problem"), py::arg("path"),
        R"doc(Proves a path's motions collision-free as `rrrt check --certify` and the
planners do (windows of exact clearance queries, the exact backend), in
path order, stopping at the first segment that is not certified. `path`:
an (N, 7) array or a .path file. Returns a dict: certified, verdict (the
CLI's wording: "certified", "collides at segment k, s = ...", "not
certified: ..."), outcome ("certified", "collision", "not certified"),
segments, certified_segments, clearance_queries, and for a failure segment,
s, pose (the (7,) pose at s, ready for Backend.collide) and reason.)doc");
}

/// rrrt.PlanResult and plan.
void bind_planning(py::module_& m) {
  py::class_<PlanResult>(m, "PlanResult", "The outcome of rrrt.plan().")
      .def_property_readonly(
          "status", [](const PlanResult& r) { return planning::to_string(r.result.status); },
          "\"exact solution\" (certified), \"discrete solution\" (omplapp:NAME baselines), \"timeout\", ... "
          "(planning/base/planner_status.h).")
      .def_property_readonly(
          "solved", [](const PlanResult& r) { return planning::solved(r.result.status); },
          "True for a certified path (rrrt's planners) or, for the omplapp:NAME baselines, "
          "one that OMPL's discrete check passed (see certified).")
      .def_property_readonly("certified", [](const PlanResult& r) { return r.result.path_certified; })
      .def_property_readonly(
          "path", [](const PlanResult& r) { return poses_to_array(r.result.path); },
          "(N, 7) poses start ... goal; (0, 7) without a path.")
      .def_property_readonly(
          "tree", [](const PlanResult& r) { return tree_dict(r.result); },
          R"doc(The search tree: poses (M, 7), parent (M,) (-1 for a root), tag
(M,) ("start", "free", "contact", "retracted", "enhancement", "goal"), time
(M,) seconds since the run began, pruned (M,).)doc")
      .def_property_readonly(
          "statistics", [](const PlanResult& r) { return py::module_::import("json").attr("loads")(r.stats_json); },
          "The statistics and settings `rrrt plan --stats-json` writes, as a dict.")
      .def_property_readonly("message", [](const PlanResult& r) { return r.result.message; })
      .def_property_readonly(
          "summary", [](const PlanResult& r) { return r.summary; }, "The line `rrrt plan` prints.")
      .def("__repr__", [](const PlanResult& r) { return "<rrrt.PlanResult: " + r.summary + ">"; });

  m.def("plan", &plan, py::arg("problem"), py::arg("planner") = "portfolio", py::arg("seed") = 1,
        py::arg("time_limit") = py::none(), py::arg("params") = py::none(), py::arg("backend") = "cgal",
        py::arg("max_iterations") = py::none(), py::arg("memory_limit") = py::none(),
        R"doc(Plans as `rrrt plan` does and returns a PlanResult (path, tree,
statistics, status). planner: portfolio (the default: birrrt raced by
work on two threads against ranged-rrt, then rrrt), rrt, ranged-rrt, rrrt, birrt,
birrrt, ompl:NAME or
omplapp:NAME[@THREADS]; seed: same seed, same tree (with max_iterations, bit for bit);
time_limit in seconds (default: the cfg's, else 60); params: {name: value}
as `--param` (see `rrrt plan --list-params`); backend: the search's
("cgal", "fcl" or "bullet"; certification is always exact); memory_limit in MB. The
GIL is released while planning. An invalid start or goal, an unknown
planner or parameter raises InputError with the CLI's message; how the
search ended is the status.)doc");
}

/// rrrt.render: figures as `rrrt render` draws them.
void bind_rendering(py::module_& m) {
  m.def("render", &render_figure, py::arg("problem"), py::arg("path") = py::none(), py::arg("tree") = py::none(),
        py::arg("out") = py::none(), py::arg("animate") = py::none(),
        R"doc(render(problem, path=None, tree=None, out=None, animate=None, **options)

Draws the problem (obstacles, the robot at start and goal), a path (an
(N, 7) array, a .path file or a PlanResult) and a tree (a PlanResult or a
tree file) offscreen, as `rrrt render` does, and returns the image as an
(H, W, 4) uint8 RGBA array (row 0 at the top); out="FILE.png" also writes
it. options are `rrrt render`'s figure options by name, dashes as
underscores: size="800x600" or (800, 600), azimuth, elevation, zoom,
look_at=(x, y, z), up="y", fit="content"|"scene"|"bounds", ortho=True,
fov, supersample, transparent=True, translucent=True, ghosts, color_by,
frame_size, no_frames=True, no_outline=True, line_scale. Bad values raise
InputError with the CLI's message (naming the option, e.g. --size).

animate="FILE.mp4" (.webm, .gif) writes a video instead, as
`rrrt render --animate` does (the robot along the path at constant DISP
speed), with fps, duration, orbit, grow=True and poses_out="FILE.path"
besides the figure options (size defaults to 1280x720), and returns a
dict: out, frames, width, height, fps, draw_seconds, encode_seconds.)doc");
}

/// Approximate backends against the exact one: validate and validate_suite.
void bind_validation(py::module_& m) {
  m.def("validate", &validate, py::arg("problem"), py::arg("samples") = 1000, py::arg("seed") = 1,
        py::arg("backends") = std::vector<std::string>{"fcl"},
        R"doc(Approximate backends against the exact one, as `rrrt validate PROBLEM.cfg
--backends fcl,bullet` runs it: `samples` uniform poses and as many
near-contact poses (bisected onto the contact space), every backend's
collision answers compared with the exact ones on the same poses. Returns a
dict: for the first backend of `backends` (default ["fcl"]) uniform,
near_contact, all ({poses, exact_collisions, agree, false_positive,
false_negative}: its false answers), disagreements (poses (K, 7), set,
index, exact, NAME, exact_distance, NAME_distance), collision_time_s, times
(distance and clearance times and distance errors per set, where it answers
distance), distance (whether it does); the same for every backend under
backends[NAME]; clearance_tolerance and the seed. Same seed, same poses and
counts.)doc");
  m.def("validate_suite", &validate_suite, py::arg("backends") = std::vector<std::string>{"fcl"},
        R"doc(The degenerate suite of `rrrt validate --suite degenerate --backends ...`:
one dict per case with its name, category, exact ground truth (truth,
truth_distance) and every backend's answers (cgal, cgal_distance, and NAME,
NAME_distance for each of `backends`, default ["fcl"]; the distance is NaN
where the backend has no distance query).)doc");
}

}  // namespace

void bind_tasks(py::module_& m) {
  bind_path_checks(m);
  bind_planning(m);
  bind_rendering(m);
  bind_validation(m);
}

}  // namespace rrrt::python

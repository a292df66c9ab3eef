// The rrrt Python module: problems, meshes and poses (this file), queries
// (queries.cpp), certification, planning, rendering and validation
// (tasks.cpp), over the libraries the rrrt program uses.
#include "apps/python/bindings.h"
#include "common/build_info.h"

#include "datasets/path_file.h"
#include "datasets/problem_scene.h"
#include "geometry/input_error.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_stats.h"
#include "planning/space/se3_space.h"

#include <pybind11/stl.h>

#include <array>
#include <cmath>

namespace rrrt::python {

Backend SceneHolder::backend(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& b = backends_[name];
  if (!b) {
    try {
      b = geometry::make_collision_backend(name, *scene_);
    } catch (...) {
      backends_.erase(name);
      throw;
    }
  }
  return {scene_, b};
}

namespace {

std::string shape_text(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) out += (k ? ", " : "") + std::to_string(a.shape(k));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

std::vector<geometry::Pose> poses_from_array(const py::handle& poses, const std::string& what, bool* single) {
  const DoubleArray a = DoubleArray::ensure(poses);  // null (error cleared) when not convertible
  if (!a) {
    throw InputError(what + ": expected a (7,) or (N, 7) array of numbers (x y z qx qy qz qw)");
  }
  const bool one = a.ndim() == 1 && a.shape(0) == 7;
  if (!one && !(a.ndim() == 2 && a.shape(1) == 7))
    throw InputError(what + ": expected a (7,) or (N, 7) array (x y z qx qy qz qw), got shape " + shape_text(a));
  if (single) *single = one;
  const std::size_t n = one ? 1 : static_cast<std::size_t>(a.shape(0));
  const double* data = a.data();
  std::vector<geometry::Pose> out;
  out.reserve(n);
  std::array<double, 7> values{};
  for (std::size_t i = 0; i < n; ++i) {
    std::copy(data + 7 * i, data + 7 * i + 7, values.begin());
    try {
      out.push_back(datasets::pose_from_values(values));
    } catch (const InputError& e) {
      throw InputError(one ? what + ": " + e.what() : what + "[" + std::to_string(i) + "]: " + e.what());
    }
  }
  return out;
}

std::vector<geometry::Pose> path_from_object(const py::handle& path, const std::string& what) {
  if (py::isinstance<py::str>(path)) return datasets::read_path(path.cast<std::string>());
  bool single = false;
  std::vector<geometry::Pose> poses = poses_from_array(path, what, &single);
  if (single) throw InputError(what + ": expected an (N, 7) array of poses or a .path file, got one pose");
  return poses;
}

py::array_t<double> poses_to_array(const std::vector<geometry::Pose>& poses) {
  py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), static_cast<py::ssize_t>(7)});
  auto r = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& p = poses[i];
    const auto k = static_cast<py::ssize_t>(i);
    r(k, 0) = p.translation.x();
    r(k, 1) = p.translation.y();
    r(k, 2) = p.translation.z();
    r(k, 3) = p.rotation.x();
    r(k, 4) = p.rotation.y();
    r(k, 5) = p.rotation.z();
    r(k, 6) = p.rotation.w();
  }
  return out;
}

py::array_t<double> pose_to_array(const geometry::Pose& pose) {
  py::array_t<double> rows = poses_to_array({pose});
  return rows.attr("reshape")(7).cast<py::array_t<double>>();
}

namespace {

py::array_t<double> vec3(const Eigen::Vector3d& v) {
  py::array_t<double> out(3);
  auto r = out.mutable_unchecked<1>();
  for (py::ssize_t k = 0; k < 3; ++k) r(k) = v[k];
  return out;
}

Eigen::Vector3d vector3_from(const py::handle& obj, const std::string& what) {
  const DoubleArray a = DoubleArray::ensure(obj);
  if (!a || a.ndim() != 1 || a.shape(0) != 3) {
    throw InputError(what + ": expected 3 numbers (x, y, z)");
  }
  const Eigen::Vector3d v(a.data()[0], a.data()[1], a.data()[2]);
  if (!v.allFinite()) throw InputError(what + ": expected 3 finite numbers (x, y, z)");
  return v;
}

geometry::TriangleMesh mesh_from_arrays(const py::handle& vertices, const py::handle& faces, const std::string& name) {
  const DoubleArray v = DoubleArray::ensure(vertices);
  if (!v || v.ndim() != 2 || v.shape(1) != 3) {
    throw InputError("vertices: expected a (V, 3) array of numbers" +
                     (v ? ", got shape " + shape_text(v) : std::string()));
  }
  py::array f = py::array::ensure(faces);
  if (!f || f.ndim() != 2 || f.shape(1) != 3 || (f.size() > 0 && f.dtype().kind() != 'i' && f.dtype().kind() != 'u')) {
    throw InputError(
        "faces: expected an (F, 3) array of integer vertex indices" +
        (f ? ", got shape " + shape_text(f) + " of dtype " + py::str(f.dtype()).cast<std::string>() : std::string()));
  }
  const auto fi = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(f);
  geometry::TriangleMesh mesh;
  mesh.name = name;
  const auto nv = static_cast<std::size_t>(v.shape(0));
  mesh.vertices.reserve(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const double* p = v.data() + 3 * i;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError("vertices[" + std::to_string(i) + "]: not a finite point (expected 3 finite numbers)");
    mesh.vertices.emplace_back(p[0], p[1], p[2]);
  }
  const auto nf = static_cast<std::size_t>(fi.shape(0));
  mesh.triangles.reserve(nf);
  for (std::size_t i = 0; i < nf; ++i) {
    geometry::TriangleMesh::Triangle t{};
    for (int k = 0; k < 3; ++k) {
      const long long index = fi.data()[3 * i + static_cast<std::size_t>(k)];
      if (index < 0 || static_cast<std::size_t>(index) >= nv)
        throw InputError("faces[" + std::to_string(i) + "]: vertex index " + std::to_string(index) +
                         " out of range (expected 0 to " + std::to_string(static_cast<long long>(nv) - 1) + ")");
      t[static_cast<std::size_t>(k)] = static_cast<int>(index);
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

py::array_t<double> vertices_array(const geometry::TriangleMesh& mesh) {
  py::array_t<double> out({static_cast<py::ssize_t>(mesh.vertices.size()), static_cast<py::ssize_t>(3)});
  auto r = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (py::ssize_t k = 0; k < 3; ++k) r(static_cast<py::ssize_t>(i), k) = mesh.vertices[i][k];
  return out;
}

py::array_t<std::int32_t> faces_array(const geometry::TriangleMesh& mesh) {
  py::array_t<std::int32_t> out({static_cast<py::ssize_t>(mesh.triangles.size()), static_cast<py::ssize_t>(3)});
  auto r = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (py::ssize_t k = 0; k < 3; ++k)
      r(static_cast<py::ssize_t>(i), k) = mesh.triangles[i][static_cast<std::size_t>(k)];
  return out;
}

py::dict stats_dict(const geometry::TriangleMesh& mesh) {
  const geometry::MeshStats s = geometry::mesh_stats(mesh);
  py::dict d;
  d["vertices"] = s.vertices;
  d["distinct_points"] = s.distinct_points;
  d["unreferenced_vertices"] = s.unreferenced_vertices;
  d["triangles"] = s.triangles;
  d["bounds"] = py::make_tuple(vec3(s.bounds.min), vec3(s.bounds.max));
  d["degenerate_triangles"] = py::dict(py::arg("total") = s.degenerate(), py::arg("repeated_index") = s.repeated_index,
                                       py::arg("repeated_point") = s.repeated_point, py::arg("collinear") = s.collinear,
                                       py::arg("first") = s.degenerate_examples);
  d["duplicate_triangles"] =
      py::dict(py::arg("total") = s.duplicate_triangles, py::arg("flipped") = s.flipped_duplicates,
               py::arg("first") = s.duplicate_examples);
  d["edges"] = py::dict(py::arg("total") = s.edges, py::arg("boundary") = s.boundary_edges,
                        py::arg("non_manifold") = s.non_manifold_edges,
                        py::arg("inconsistently_oriented") = s.inconsistent_edges);
  d["closed"] = s.closed;
  d["closed_without_duplicates"] = s.closed_without_duplicates;
  d["consistently_oriented"] = s.consistently_oriented;
  d["components"] = s.components;
  return d;
}

geometry::Bounds3 bounds_from(const py::handle& lo, const py::handle& hi) {
  geometry::Bounds3 b{vector3_from(lo, "bounds min"), vector3_from(hi, "bounds max")};
  if (!(b.min.array() <= b.max.array()).all()) throw InputError("bounds: min is above max on some axis");
  return b;
}

/// rrrt.Mesh and load_mesh.
void bind_mesh_class(py::module_& m) {
  py::class_<geometry::TriangleMesh>(m, "Mesh", R"doc(A triangle soup: vertices (V, 3) float64 and faces (F, 3) vertex
indices, kept exactly as given (nothing merged, repaired or re-oriented).

Mesh(vertices, faces, name="") checks its input: an InputError (a
ValueError) names the array, the row and what was expected for a wrong
shape, a non-integer faces array, a non-finite coordinate or an index out
of range.)doc")
      .def(py::init([](const py::handle& vertices, const py::handle& faces, const std::string& name) {
             return mesh_from_arrays(vertices, faces, name);
           }),
           py::arg("vertices"), py::arg("faces"), py::arg("name") = "")
      .def_property_readonly("vertices", &vertices_array, "(V, 3) float64 copy of the vertices.")
      .def_property_readonly("faces", &faces_array, "(F, 3) int32 copy of the vertex index triples.")
      .def_readonly("name", &geometry::TriangleMesh::name,
                    "Where the mesh came from (file or generator), or the given name.")
      .def_property_readonly("num_triangles", &geometry::TriangleMesh::num_triangles)
      .def("stats", &stats_dict, R"doc(The statistics `rrrt mesh-info` reports, as a dict: vertices,
distinct_points, unreferenced_vertices, triangles, bounds (min, max),
degenerate_triangles {total, repeated_index, repeated_point, collinear,
first}, duplicate_triangles {total, flipped, first}, edges {total, boundary,
non_manifold, inconsistently_oriented}, closed, closed_without_duplicates,
consistently_oriented, components. Points are compared by exact coordinate
equality; collinearity is CGAL's exact predicate.)doc")
      .def("__repr__", [](const geometry::TriangleMesh& mesh) {
        return "<rrrt.Mesh '" + mesh.name + "': " + std::to_string(mesh.vertices.size()) + " vertices, " +
               std::to_string(mesh.triangles.size()) + " triangles>";
      });

  m.def(
      "load_mesh", [](const std::string& file) { return geometry::read_mesh(file); }, py::arg("file"),
      R"doc(Reads a mesh file (.off .obj .stl .ply through CGAL's readers in double,
.dae through assimp in float) as `rrrt mesh-info` does. Raises InputError
(a ValueError) naming the file, the line and what was expected for a
missing, empty, truncated or malformed file.)doc");
}

/// rrrt.Scene.
void bind_scene_class(py::module_& m) {
  py::class_<SceneHolder, std::shared_ptr<SceneHolder>>(m, "Scene",
                                                        R"doc(One robot (body frame) and obstacles (world frame),
the input of a collision backend. Scene(robot, obstacles): robot a Mesh,
obstacles a list of Meshes. Backends are built on first use, one per name,
and shared.)doc")
      .def(py::init([](const geometry::TriangleMesh& robot, const std::vector<geometry::TriangleMesh>& obstacles) {
             return std::make_shared<SceneHolder>(geometry::Scene{robot, obstacles});
           }),
           py::arg("robot"), py::arg("obstacles"))
      .def_property_readonly("robot", [](const SceneHolder& s) { return s.scene().robot; })
      .def_property_readonly("obstacles", [](const SceneHolder& s) { return s.scene().obstacles; })
      .def("backend", &SceneHolder::backend, py::arg("name") = "cgal",
           R"doc(The collision backend `name` over this scene: "cgal" (exact, the
default), "fcl" or "bullet" (approximate). Built once per name. Raises InputError for
an unknown name or an empty robot.)doc");
}

/// rrrt.Problem and load_problem.
void bind_problem_class(py::module_& m) {
  py::class_<Problem>(m, "Problem", R"doc(A planning problem read from an OMPL.app-style .cfg with its scene
loaded as `rrrt plan` loads it (the robot re-centred by OMPL.app's rule
unless [rrrt] robot_origin = mesh). Poses are (7,) float64 arrays
x y z qx qy qz qw.)doc")
      .def_property_readonly("name", [](const Problem& p) { return p.problem.name; })
      .def_property_readonly("file", [](const Problem& p) { return p.problem.file; })
      .def_property_readonly("robot_mesh", [](const Problem& p) { return p.problem.robot_mesh; })
      .def_property_readonly("world_mesh", [](const Problem& p) { return p.problem.world_mesh; })
      .def_property_readonly("start", [](const Problem& p) { return pose_to_array(p.problem.start); })
      .def_property_readonly("goal", [](const Problem& p) { return pose_to_array(p.problem.goal); })
      .def_property_readonly(
          "bounds",
          [](const Problem& p) { return py::make_tuple(vec3(p.problem.bounds.min), vec3(p.problem.bounds.max)); },
          "(min, max) of the robot origin's position, world frame.")
      .def_property_readonly(
          "time_limit", [](const Problem& p) { return p.problem.time_limit; },
          "[benchmark] time_limit in seconds, or None.")
      .def_property_readonly("scene", [](const Problem& p) { return p.scene; })
      .def_property_readonly(
          "robot", [](const Problem& p) { return p.scene->scene().robot; }, "The robot mesh in its body frame.")
      .def_property_readonly(
          "world", [](const Problem& p) { return p.scene->scene().obstacles.front(); },
          "The world mesh (one obstacle), world frame.")
      .def(
          "backend", [](Problem& p, const std::string& name) { return p.scene->backend(name); },
          py::arg("name") = "cgal", "The scene's collision backend `name` (\"cgal\" or \"fcl\"), built once.")
      .def("__repr__",
           [](const Problem& p) { return "<rrrt.Problem '" + p.problem.name + "' from " + p.problem.file + ">"; });

  m.def(
      "load_problem",
      [](const std::string& file) {
        Problem p;
        p.problem = datasets::read_problem(file);
        p.scene = std::make_shared<SceneHolder>(datasets::load_scene(p.problem));
        return p;
      },
      py::arg("file"), R"doc(Reads a problem file (.cfg) and its meshes, as `rrrt plan` does.
Raises InputError (a ValueError) with the CLI's message, naming the file,
the line or key and what was expected.)doc");
}

/// .path files and random poses.
void bind_path_functions(py::module_& m) {
  m.def(
      "load_path", [](const std::string& file) { return poses_to_array(datasets::read_path(file)); }, py::arg("file"),
      "Reads an OMPL.app .path file as an (N, 7) array x y z qx qy qz qw. InputError names the file and line.");
  m.def(
      "save_path",
      [](const py::handle& poses, const std::string& file) {
        datasets::write_path(path_from_object(poses, "poses"), file);
      },
      py::arg("poses"), py::arg("file"), "Writes (N, 7) poses as a .path file (17 digits, atomically).");

  m.def(
      "random_poses",
      [](const Problem& p, std::size_t count, std::uint64_t seed) {
        return poses_to_array(planning::sample_uniform_poses(p.problem.bounds, count, seed));
      },
      py::arg("problem"), py::arg("count"), py::arg("seed"),
      R"doc(count poses uniform in the problem's bounds with rotations uniform on
SO(3), from one generator seeded with `seed` (the poses `rrrt validate`
and the batch micro-benchmark draw): same seed, same poses.)doc");
  m.def(
      "random_poses",
      [](const py::handle& lo, const py::handle& hi, std::size_t count, std::uint64_t seed) {
        return poses_to_array(planning::sample_uniform_poses(bounds_from(lo, hi), count, seed));
      },
      py::arg("min"), py::arg("max"), py::arg("count"), py::arg("seed"),
      "The same within the box [min, max] (3 numbers each).");
}

}  // namespace

void bind_meshes(py::module_& m) {
  bind_mesh_class(m);
  bind_scene_class(m);
  bind_problem_class(m);
  bind_path_functions(m);
}

}  // namespace rrrt::python

PYBIND11_MODULE(_rrrt, m) {
  namespace py = pybind11;
  m.doc() = R"doc(rrrt: retraction-based RRT planning on exact geometry, from Python.

The same libraries as the rrrt program: problems and meshes, collision,
distance and contact queries on the exact backend ("cgal") and FCL,
certification and the discrete path check, planning, rendering and the
validation of FCL against the exact backend.

Poses are x y z qx qy qz qw (OMPL's SE(3) order, the quaternion with w
last, as in .path files and `rrrt check --pose`): one pose a (7,) array,
a batch an (N, 7) array. Quaternions must be unit to within 1e-6 and are
normalized. Bad input raises rrrt.InputError, a ValueError carrying the
CLI's message (file, line, value and what was expected).)doc";
  // InputError -> rrrt.InputError (a ValueError) with the CLI's message;
  // bytes from a binary file that are not UTF-8 become \x escapes.
  static py::exception<rrrt::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const rrrt::InputError& e) {
      const std::string what = e.what();
      PyObject* message = PyUnicode_DecodeUTF8(what.data(), static_cast<Py_ssize_t>(what.size()), "backslashreplace");
      PyErr_SetObject(input_error.ptr(), message);
      Py_XDECREF(message);
    }
  });
  m.attr("__version__") = rrrt::app::build_info().version;
  m.attr("__revision__") = rrrt::app::build_info().revision;
  rrrt::python::bind_meshes(m);
  rrrt::python::bind_queries(m);
  rrrt::python::bind_tasks(m);
  rrrt::python::bind_pictures(m);
}

// rrrt.Backend: collision, distance and contact queries on one pose or a
// batch, the batch with the GIL released.
#include "apps/python/bindings.h"

#include "geometry/input_error.h"

#include <pybind11/stl.h>

#include <initializer_list>
#include <limits>
#include <utility>

namespace rrrt::python {
namespace {

using geometry::Pose;

template <typename T>
py::array_t<T> rows(std::size_t n, std::size_t columns) {
  if (columns == 1) return py::array_t<T>(static_cast<py::ssize_t>(n));
  return py::array_t<T>({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(columns)});
}

void put3(double* out, const Eigen::Vector3d& v) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}

void put_pair(std::int32_t* out, const geometry::TrianglePair& p) {
  out[0] = p.obstacle;
  out[1] = p.obstacle_triangle;
  out[2] = p.robot_triangle;
}

// The answer of a query as a dict of arrays: as they are for a batch, their
// first row (a Python scalar for one column) for one pose.
py::dict answer(bool single, std::initializer_list<std::pair<const char*, py::array>> columns) {
  py::dict d;
  for (const auto& [name, a] : columns) {
    if (!single)
      d[name] = a;
    else if (a.ndim() == 1)
      d[name] = a.attr("item")(0);
    else
      d[name] = a.attr("__getitem__")(0);
  }
  return d;
}

// One loop over the poses with the GIL released: `query(i, pose)` writes
// into buffers allocated before (numpy arrays may not be created without it).
template <typename Query>
void for_each_pose(const std::vector<Pose>& poses, Query&& query) {
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < poses.size(); ++i) query(i, poses[i]);
}

py::object collide(const Backend& b, const py::handle& pose_arg, bool witness) {
  bool single = false;
  const std::vector<Pose> poses = poses_from_array(pose_arg, "poses", &single);
  const std::size_t n = poses.size();
  auto hit = rows<bool>(n, 1);
  bool* hit_out = hit.mutable_data();
  const geometry::CollisionBackend& backend = *b.backend;
  if (!witness) {
    for_each_pose(poses, [&](std::size_t i, const Pose& p) { hit_out[i] = backend.in_collision(p); });
    if (single) return py::bool_(hit_out[0]);
    return std::move(hit);
  }
  auto contained = rows<bool>(n, 1);
  auto undecided = rows<bool>(n, 1);
  auto pair = rows<std::int32_t>(n, 3);
  bool* contained_out = contained.mutable_data();
  bool* undecided_out = undecided.mutable_data();
  std::int32_t* pair_out = pair.mutable_data();
  for_each_pose(poses, [&](std::size_t i, const Pose& p) {
    geometry::CollisionResult r;
    backend.collide(p, geometry::CollisionRequest{}, r);
    undecided_out[i] = r.status == geometry::QueryStatus::Undecided;
    hit_out[i] = r.in_collision || undecided_out[i];
    contained_out[i] = r.by_containment;
    put_pair(pair_out + 3 * i, r.pairs.empty() ? geometry::TrianglePair{} : r.pairs.front());
  });
  return answer(single,
                {{"in_collision", hit}, {"by_containment", contained}, {"undecided", undecided}, {"pair", pair}});
}

py::object distance(const Backend& b, const py::handle& pose_arg, double upper_bound, bool witnesses) {
  bool single = false;
  const std::vector<Pose> poses = poses_from_array(pose_arg, "poses", &single);
  if (!(upper_bound > 0)) throw InputError("upper_bound: expected a positive number of scene units (or inf)");
  const std::size_t n = poses.size();
  auto dist = rows<double>(n, 1);
  auto robot_point = rows<double>(witnesses ? n : 0, 3);
  auto obstacle_point = rows<double>(witnesses ? n : 0, 3);
  auto pair = rows<std::int32_t>(witnesses ? n : 0, 3);
  double* d_out = dist.mutable_data();
  double* rp = robot_point.mutable_data();
  double* op = obstacle_point.mutable_data();
  std::int32_t* pp = pair.mutable_data();
  const geometry::CollisionBackend& backend = *b.backend;
  geometry::DistanceRequest request;
  request.upper_bound = upper_bound;
  for_each_pose(poses, [&](std::size_t i, const Pose& p) {
    geometry::DistanceResult r;
    backend.distance(p, request, r);
    d_out[i] = r.distance;
    if (!witnesses) return;
    put3(rp + 3 * i, r.robot_point);
    put3(op + 3 * i, r.obstacle_point);
    put_pair(pp + 3 * i, r.pair);
  });
  if (!witnesses) return single ? py::object(py::float_(d_out[0])) : py::object(dist);
  return answer(single,
                {{"distance", dist}, {"robot_point", robot_point}, {"obstacle_point", obstacle_point}, {"pair", pair}});
}

py::dict contacts(const Backend& b, const py::handle& pose_arg, double eps, std::size_t max_pairs) {
  bool single = false;
  const std::vector<Pose> poses = poses_from_array(pose_arg, "poses", &single);
  if (!(eps >= 0) || eps == std::numeric_limits<double>::infinity())
    throw InputError("eps: expected a finite distance >= 0 (scene units)");
  geometry::ContactRequest request;
  request.eps = eps;
  request.max_pairs = max_pairs;
  std::vector<geometry::ContactResult> results(poses.size());
  const geometry::CollisionBackend& backend = *b.backend;
  for_each_pose(poses, [&](std::size_t i, const Pose& p) { backend.contacts(p, request, results[i]); });
  std::size_t k = 0;
  for (const auto& r : results) k += r.pairs.size();
  auto pose_index = rows<std::int64_t>(k, 1);
  auto triangles = rows<std::int32_t>(k, 3);
  auto robot_feature = rows<std::int32_t>(k, 3);
  auto obstacle_feature = rows<std::int32_t>(k, 3);
  auto robot_point = rows<double>(k, 3);
  auto obstacle_point = rows<double>(k, 3);
  auto normal = rows<double>(k, 3);
  auto separation = rows<double>(k, 1);
  auto side = rows<std::int8_t>(k, 1);
  auto hit = rows<bool>(poses.size(), 1);
  auto truncated = rows<bool>(poses.size(), 1);
  py::list kinds;
  std::size_t j = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    hit.mutable_data()[i] = results[i].in_collision || results[i].status == geometry::QueryStatus::Undecided;
    truncated.mutable_data()[i] = results[i].truncated;
    for (const auto& c : results[i].pairs) {
      pose_index.mutable_data()[j] = static_cast<std::int64_t>(i);
      put_pair(triangles.mutable_data() + 3 * j, c.triangles);
      for (std::size_t a = 0; a < 3; ++a) {
        robot_feature.mutable_data()[3 * j + a] = c.robot_feature[a];
        obstacle_feature.mutable_data()[3 * j + a] = c.obstacle_feature[a];
      }
      put3(robot_point.mutable_data() + 3 * j, c.robot_point);
      put3(obstacle_point.mutable_data() + 3 * j, c.obstacle_point);
      put3(normal.mutable_data() + 3 * j, c.normal);
      separation.mutable_data()[j] = c.separation;
      side.mutable_data()[j] = static_cast<std::int8_t>(c.exact_side);
      kinds.append(geometry::feature_kind_name(c.kind));
      ++j;
    }
  }
  py::dict d;
  d["pose"] = pose_index;
  d["kind"] = py::module_::import("numpy").attr("array")(kinds, "U2");
  d["triangles"] = triangles;
  d["robot_feature"] = robot_feature;
  d["obstacle_feature"] = obstacle_feature;
  d["robot_point"] = robot_point;
  d["obstacle_point"] = obstacle_point;
  d["normal"] = normal;
  d["separation"] = separation;
  d["exact_side"] = side;
  d.attr("update")(answer(single, {{"in_collision", hit}, {"truncated", truncated}}));
  return d;
}

}  // namespace

void bind_queries(py::module_& m) {
  py::class_<Backend>(m, "Backend", R"doc(A collision backend over a fixed scene (Problem.backend(name) or
Scene.backend(name)): "cgal", the exact backend, "fcl", FCL's OBBRSS, or "bullet", Bullet's GImpact.

Every query takes one pose, a (7,) array x y z qx qy qz qw, or a batch,
an (N, 7) array, and answers a scalar or dict of scalars for one pose and
numpy arrays for a batch. A batch is answered in C++ with the GIL released
(other Python threads run meanwhile), with the same answers as the same
poses one by one. Queries are thread safe.)doc")
      .def_property_readonly("name", [](const Backend& b) { return b.backend->name(); })
      .def_property_readonly(
          "exact", [](const Backend& b) { return b.backend->capabilities().exact; },
          "True when collision answers are decided by exact predicates.")
      .def_property_readonly("capabilities",
                             [](const Backend& b) {
                               const auto c = b.backend->capabilities();
                               return py::dict(py::arg("exact") = c.exact, py::arg("distance") = c.distance,
                                               py::arg("contacts") = c.contacts, py::arg("containment") = c.containment,
                                               py::arg("clearance") = c.clearance);
                             })
      .def("collide", &collide, py::arg("poses"), py::arg("witness") = false,
           R"doc(Collision query (touching counts as collision; containment of closed
meshes is tested; an undecided answer counts as collision, never as free).

witness=False: bool, or an (N,) bool array.
witness=True: a dict with in_collision, by_containment, undecided and pair
(obstacle, obstacle_triangle, robot_triangle) of the first intersecting
pair, -1 where there is none; arrays of N rows for a batch.)doc")
      .def("distance", &distance, py::arg("poses"), py::arg("upper_bound") = std::numeric_limits<double>::infinity(),
           py::arg("witnesses") = false,
           R"doc(Minimum distance between the robot's and the obstacles' surfaces
(scene units; 0 exactly when in collision, containment included; the exact
backend reports a free pose whose gap rounds to 0 as the smallest positive
double). Beyond upper_bound only a lower bound (>= upper_bound) is given.

witnesses=False: float, or an (N,) float64 array.
witnesses=True: a dict with distance, robot_point and obstacle_point (world
frame closest points) and pair (obstacle, obstacle_triangle,
robot_triangle).)doc")
      .def("contacts", &contacts, py::arg("poses"), py::arg("eps") = 1e-3, py::arg("max_pairs") = 256,
           R"doc(Contact pairs: robot and obstacle features within eps (scene units) of
each other, closest first, at most max_pairs per pose (the exact backend
only; FCL raises RuntimeError). A dict of K rows over all poses: pose (the
row's pose index), kind ("VF", "FV", "EE", "VE", "EV", "VV"), triangles
(obstacle, obstacle_triangle, robot_triangle), robot_feature and
obstacle_feature (vertex indices, -1 padded), robot_point, obstacle_point
and normal (world frame; the normal points from the obstacle feature to the
robot's free side), separation (signed, floating point) and exact_side (the
exact orientation predicate's sign, 0 when touching); plus in_collision and
truncated per pose (scalars for one pose).)doc")
      .def("__repr__", [](const Backend& b) { return "<rrrt.Backend '" + b.backend->name() + "'>"; });
}

}  // namespace rrrt::python

#pragma once
// The Python module's shared pieces (apps/python/*.cpp): the wrapped types,
// pose and mesh conversions from numpy. Plain rrrt interfaces only: no CGAL,
// FCL, OMPL or OSMesa header reaches these translation units.
#include "common/args.h"
#include "datasets/problem_file.h"
#include "geometry/collision_backend.h"
#include "geometry/pose.h"
#include "geometry/scene.h"
#include "render/planning_figure.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rrrt::python {

namespace py = pybind11;

/// A C-contiguous float64 array (any array-like is converted).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A collision backend and the scene it was built over (kept alive with it).
struct Backend {
  std::shared_ptr<const geometry::Scene> scene;
  std::shared_ptr<const geometry::CollisionBackend> backend;
};

/// A Scene built once; its backends built on first use, one per name.
class SceneHolder {
 public:
  explicit SceneHolder(geometry::Scene scene) : scene_(std::make_shared<const geometry::Scene>(std::move(scene))) {}
  const geometry::Scene& scene() const { return *scene_; }
  const std::shared_ptr<const geometry::Scene>& scene_ptr() const { return scene_; }
  /// Throws InputError for an unknown name or an unusable scene.
  Backend backend(const std::string& name);

 private:
  std::shared_ptr<const geometry::Scene> scene_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const geometry::CollisionBackend>> backends_;
};

/// A problem file and its loaded scene.
struct Problem {
  datasets::Problem problem;
  std::shared_ptr<SceneHolder> scene;
};

/// Poses from a (7,) or (N, 7) array, rows x y z qx qy qz qw (OMPL's SE(3)
/// order, the .path files' and `rrrt check --pose`'s). `single` tells which.
/// Throws InputError "WHAT[i]: ..." for a non-finite value or a non-unit
/// quaternion (datasets::pose_from_values), and for a wrong shape.
std::vector<geometry::Pose> poses_from_array(const py::handle& poses, const std::string& what, bool* single = nullptr);
/// A path: an (N, 7) array or the name of a .path file (datasets::read_path).
std::vector<geometry::Pose> path_from_object(const py::handle& path, const std::string& what);
/// (N, 7) float64 rows x y z qx qy qz qw.
py::array_t<double> poses_to_array(const std::vector<geometry::Pose>& poses);
/// (7,) float64.
py::array_t<double> pose_to_array(const geometry::Pose& pose);

/// What rrrt.render and rrrt.view draw: the problem's start and goal, a
/// path (an (N, 7) array, a .path file or a PlanResult) and a tree (a
/// PlanResult or a tree file). Throws InputError.
render::PlanningFigureData figure_data(const Problem& p, const py::handle& path, const py::handle& tree);
/// Keyword options as the CLI's options of `specs` (see tasks.cpp).
app::Args figure_args(const py::kwargs& options, const std::vector<app::OptionSpec>& specs);
/// rrrt.render(animate=FILE): the video, and a dict of how it went.
py::object animate_figure(const Problem& p, const py::handle& path, const py::handle& tree, const std::string& video,
                          const py::kwargs& options);

void bind_meshes(py::module_& m);
void bind_queries(py::module_& m);
void bind_tasks(py::module_& m);
void bind_pictures(py::module_& m);

}  // namespace rrrt::python

#include "datasets/problem_scene.h"

#include "geometry/input_error.h"

namespace rrrt::datasets {

geometry::Scene load_scene(const Problem& problem, SceneLoadInfo* info_out) {
  SceneLoadInfo info;
  geometry::Scene scene;
  scene.robot = geometry::read_mesh(problem.robot_mesh, &info.robot);
  scene.obstacles.push_back(geometry::read_mesh(problem.world_mesh, &info.world));
  if (problem.robot_origin == "mean") {
    info.robot_origin = geometry::ompl_app_robot_origin(problem.robot_mesh, info.robot);
  } else if (problem.robot_origin != "mesh") {
    throw InputError("robot_origin '" + problem.robot_origin + "' (expected mean or mesh)", problem.file);
  }
  for (auto& v : scene.robot.vertices) v -= info.robot_origin;
  if (info_out) *info_out = info;
  return scene;
}

}  // namespace rrrt::datasets

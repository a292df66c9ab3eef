#include "geometry/backend_input.h"

#include "geometry/input_error.h"

namespace rrrt::geometry {
namespace {

void check_mesh(const TriangleMesh& mesh, const std::string& what) {
  const auto nv = static_cast<long long>(mesh.vertices.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int v : mesh.triangles[f])
      if (v < 0 || v >= nv)
        throw InputError(what + ": triangle " + std::to_string(f) + " has vertex index " + std::to_string(v) +
                         ", expected an index in [0, " + std::to_string(nv) + ")");
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw InputError(what + ": vertex " + std::to_string(v) +
                       " has a non-finite coordinate, expected finite numbers");
}

}  // namespace

std::string mesh_label(const TriangleMesh& mesh, const std::string& role) {
  return role + (mesh.name.empty() ? std::string() : " '" + mesh.name + "'");
}

void check_backend_scene(const Scene& scene) {
  const std::string robot_label = mesh_label(scene.robot, "robot mesh");
  if (scene.robot.empty()) throw InputError(robot_label + " has no triangles, expected a non-empty robot");
  check_mesh(scene.robot, robot_label);
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
    check_mesh(scene.obstacles[k], mesh_label(scene.obstacles[k], "obstacle " + std::to_string(k) + " mesh"));
}

Eigen::Matrix3d checked_rotation(const Pose& pose) {
  const Eigen::Vector4d q = pose.rotation.coeffs();
  if (!q.allFinite() || !pose.translation.allFinite())
    throw InputError("robot pose has a non-finite coordinate (expected finite x y z qx qy qz qw)");
  if (!(q.norm() > 0)) throw InputError("robot pose has a zero quaternion (expected a unit quaternion)");
  return Eigen::Quaterniond(q / q.norm()).toRotationMatrix();
}

ScopedQueryTimer::~ScopedQueryTimer() {
  const auto d = std::chrono::steady_clock::now() - start_;
  count_.fetch_add(1, std::memory_order_relaxed);
  ns_.fetch_add(static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(d).count()),
                std::memory_order_relaxed);
}

}  // namespace rrrt::geometry

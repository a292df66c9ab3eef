#include "render/render_scene.h"

#include <Eigen/Geometry>

namespace rrrt::render {

std::vector<Eigen::Vector3d> scene_points(const RenderScene& scene) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& instance : scene.meshes) {
    if (!instance.mesh) continue;
    const auto& mesh = *instance.mesh;
    // Only vertices that triangles use: a soup may carry unused points.
    std::vector<char> used(mesh.vertices.size(), 0);
    for (const auto& t : mesh.triangles)
      for (int k : t)
        if (k >= 0 && static_cast<std::size_t>(k) < used.size()) used[static_cast<std::size_t>(k)] = 1;
    const Eigen::Affine3d transform(instance.transform);
    for (std::size_t i = 0; i < used.size(); ++i)
      if (used[i]) out.push_back(transform * mesh.vertices[i]);
  }
  for (const auto& line : scene.polylines) out.insert(out.end(), line.points.begin(), line.points.end());
  for (const auto& seg : scene.segments) out.insert(out.end(), seg.endpoints.begin(), seg.endpoints.end());
  for (const auto& pts : scene.points) out.insert(out.end(), pts.positions.begin(), pts.positions.end());
  for (const auto& set : scene.frames)
    for (const auto& f : set.frames) {
      out.push_back(f.origin);
      for (int k = 0; k < 3; ++k) out.push_back(f.origin + f.size * f.rotation.col(k));
    }
  return out;
}

}  // namespace rrrt::render

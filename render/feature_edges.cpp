#include "render/feature_edges.h"

#include "render/distinct_triangles.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace rrrt::render {

std::vector<Eigen::Vector3d> feature_edges(const geometry::TriangleMesh& mesh, double crease_angle_deg) {
  const std::vector<int> weld = weld_vertices(mesh);

  struct Incidence {
    int face;
    bool forward;  // the face runs along the edge from the smaller to the larger id
  };
  std::map<std::pair<int, int>, std::vector<Incidence>> edges;
  std::vector<Eigen::Vector3d> normals(mesh.triangles.size(), Eigen::Vector3d::Zero());
  for (const std::size_t f : distinct_triangles(mesh, weld)) {
    const auto& t = mesh.triangles[f];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!(n.norm() > 1e-12 * longest)) continue;
    normals[f] = n.normalized();
    for (int k = 0; k < 3; ++k) {
      const int u = weld[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
      const int w = weld[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 1) % 3)])];
      if (u == w) continue;
      edges[{std::min(u, w), std::max(u, w)}].push_back({static_cast<int>(f), u < w});
    }
  }

  const double cos_crease = std::cos(crease_angle_deg * 3.14159265358979323846 / 180.0);
  std::vector<Eigen::Vector3d> out;
  for (const auto& [key, faces] : edges) {
    bool feature = faces.size() != 2;
    if (!feature) {
      const Eigen::Vector3d& n0 = normals[static_cast<std::size_t>(faces[0].face)];
      Eigen::Vector3d n1 = normals[static_cast<std::size_t>(faces[1].face)];
      // Consistently oriented neighbours run along the shared edge in opposite directions.
      if (faces[0].forward == faces[1].forward) n1 = -n1;
      feature = n0.dot(n1) < cos_crease;
    }
    if (!feature) continue;
    out.push_back(mesh.vertices[static_cast<std::size_t>(key.first)]);
    out.push_back(mesh.vertices[static_cast<std::size_t>(key.second)]);
  }
  return out;
}

}  // namespace rrrt::render

#include "render/distinct_triangles.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>

namespace rrrt::render {

std::vector<int> weld_vertices(const geometry::TriangleMesh& mesh) {
  std::map<std::array<double, 3>, int> first;
  std::vector<int> weld(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& p = mesh.vertices[i];
    const std::array<double, 3> key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
    weld[i] = first.emplace(key, static_cast<int>(i)).first->second;
  }
  return weld;
}

std::vector<std::size_t> distinct_triangles(const geometry::TriangleMesh& mesh, const std::vector<int>& weld) {
  const auto nv = static_cast<int>(mesh.vertices.size());
  std::set<std::array<int, 3>> seen;
  std::vector<std::size_t> out;
  out.reserve(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    if (std::any_of(t.begin(), t.end(), [&](int k) { return k < 0 || k >= nv; })) continue;
    std::array<int, 3> key{weld[static_cast<std::size_t>(t[0])], weld[static_cast<std::size_t>(t[1])],
                           weld[static_cast<std::size_t>(t[2])]};
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second) out.push_back(f);
  }
  return out;
}

}  // namespace rrrt::render

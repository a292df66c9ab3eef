#include "geometry/cgal/soup_topology.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace rrrt::geometry::cgal {

bool SoupTopology::any_closed() const {
  return std::any_of(closed.begin(), closed.end(), [](std::uint8_t c) { return c != 0; });
}

namespace {

struct UnionFind {
  std::vector<std::int32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::int32_t find(std::int32_t x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      auto& px = parent[static_cast<std::size_t>(x)];
      px = parent[static_cast<std::size_t>(px)];
      x = px;
    }
    return x;
  }
  void unite(std::int32_t a, std::int32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
};

// Canonical id per vertex: equal coordinates (as doubles compare: -0 == 0)
// give equal ids.
std::vector<std::int32_t> canonical_vertices(const TriangleMesh& mesh) {
  const std::size_t n = mesh.vertices.size();
  std::vector<std::int32_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  auto less = [&](std::int32_t a, std::int32_t b) {
    const auto& p = mesh.vertices[static_cast<std::size_t>(a)];
    const auto& q = mesh.vertices[static_cast<std::size_t>(b)];
    return std::tie(p[0], p[1], p[2]) < std::tie(q[0], q[1], q[2]);
  };
  std::sort(idx.begin(), idx.end(), less);
  std::vector<std::int32_t> canon(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool same = i > 0 && !less(idx[i - 1], idx[i]);
    canon[static_cast<std::size_t>(idx[i])] = same ? canon[static_cast<std::size_t>(idx[i - 1])] : idx[i];
  }
  return canon;
}

}  // namespace

SoupTopology analyze_soup(const TriangleMesh& mesh) {
  SoupTopology topo;
  const std::vector<std::int32_t> canon = canonical_vertices(mesh);
  auto cv = [&](int v) { return canon[static_cast<std::size_t>(v)]; };

  UnionFind uf(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    uf.unite(cv(t[0]), cv(t[1]));
    uf.unite(cv(t[0]), cv(t[2]));
  }
  // Number the components in order of first appearance.
  std::vector<std::int32_t> root_to_component(mesh.vertices.size(), -1);
  topo.component.resize(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::int32_t root = uf.find(cv(mesh.triangles[f][0]));
    auto& c = root_to_component[static_cast<std::size_t>(root)];
    if (c < 0) {
      c = static_cast<std::int32_t>(topo.representative.size());
      topo.representative.push_back(mesh.triangles[f][0]);
    }
    topo.component[f] = c;
  }

  // Directed edges (component, min, max, +1 for min->max / -1 for max->min).
  struct Edge {
    std::int32_t comp, lo, hi, dir;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::int32_t a = cv(mesh.triangles[f][0]), b = cv(mesh.triangles[f][1]), c = cv(mesh.triangles[f][2]);
    if (a == b || b == c || a == c) continue;
    const std::int32_t vs[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const std::int32_t u = vs[k], v = vs[(k + 1) % 3];
      edges.push_back({topo.component[f], std::min(u, v), std::max(u, v), u < v ? 1 : -1});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return std::tie(x.comp, x.lo, x.hi, x.dir) < std::tie(y.comp, y.lo, y.hi, y.dir);
  });
  topo.closed.assign(topo.representative.size(), 0);
  std::vector<std::uint8_t> has_edges(topo.representative.size(), 0), broken(topo.representative.size(), 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].comp == edges[i].comp && edges[j].lo == edges[i].lo &&
           edges[j].hi == edges[i].hi)
      ++j;
    const auto comp = static_cast<std::size_t>(edges[i].comp);
    has_edges[comp] = 1;
    // Exactly one use in each direction: sorted by dir, that is (-1, +1).
    if (j - i != 2 || edges[i].dir != -1 || edges[i + 1].dir != 1) broken[comp] = 1;
    i = j;
  }
  for (std::size_t c = 0; c < topo.closed.size(); ++c) topo.closed[c] = has_edges[c] && !broken[c];
  return topo;
}

}  // namespace rrrt::geometry::cgal

#include "geometry/mesh_stats.h"

#include "geometry/cgal/exact_collinear.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <tuple>

namespace rrrt::geometry {

namespace {

// Point id of every vertex: equal ids exactly when the coordinates are equal.
std::vector<int> point_ids(const TriangleMesh& mesh, std::size_t& distinct) {
  const std::size_t n = mesh.vertices.size();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto key = [&mesh](int i) {
    const auto& p = mesh.vertices[static_cast<std::size_t>(i)];
    return std::make_tuple(p.x(), p.y(), p.z());
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<int> id(n, -1);
  int next = -1;
  for (std::size_t k = 0; k < n; ++k) {
    if (k == 0 || key(order[k]) != key(order[k - 1])) ++next;
    id[static_cast<std::size_t>(order[k])] = next;
  }
  distinct = static_cast<std::size_t>(next + 1);
  return id;
}

struct UnionFind {
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
  std::vector<int> parent;
};

// One use of an edge {lo, hi} by a triangle; dir +1 when the triangle runs
// lo -> hi, -1 for hi -> lo, 0 when the triangle has no direction.
struct EdgeUse {
  int lo, hi, dir, triangle;
};

// Canonical cyclic form of an oriented triangle of distinct points: rotated
// so the smallest id comes first. Two such triangles have the same
// orientation exactly when their canonical forms are equal.
std::array<int, 3> canonical_cycle(std::array<int, 3> p) {
  while (p[0] > p[1] || p[0] > p[2]) std::rotate(p.begin(), p.begin() + 1, p.end());
  return p;
}

struct EdgeCounts {
  std::size_t edges = 0, boundary = 0, non_manifold = 0, inconsistent = 0, components = 0;
  bool closed() const { return edges > 0 && boundary == 0 && non_manifold == 0; }
};

// Edge statistics over the uses (sorted by edge), ignoring the triangles
// marked in `skip` (empty: none skipped).
EdgeCounts count_edges(const std::vector<EdgeUse>& uses, std::size_t triangles, const std::vector<char>& skip) {
  const auto kept = [&skip](const EdgeUse& u) { return skip.empty() || !skip[static_cast<std::size_t>(u.triangle)]; };
  EdgeCounts c;
  UnionFind components(triangles);
  std::size_t begin = 0;
  while (begin < uses.size()) {
    std::size_t end = begin;
    std::vector<const EdgeUse*> group;
    while (end < uses.size() && uses[end].lo == uses[begin].lo && uses[end].hi == uses[begin].hi) {
      if (kept(uses[end])) group.push_back(&uses[end]);
      ++end;
    }
    begin = end;
    if (group.empty()) continue;
    ++c.edges;
    if (group.size() == 1) ++c.boundary;
    if (group.size() > 2) ++c.non_manifold;
    if (group.size() == 2 && group[0]->dir != 0 && group[0]->dir == group[1]->dir) ++c.inconsistent;
    for (const EdgeUse* u : group) components.unite(group.front()->triangle, u->triangle);
  }
  for (std::size_t f = 0; f < triangles; ++f)
    if ((skip.empty() || !skip[f]) && components.find(static_cast<int>(f)) == static_cast<int>(f)) ++c.components;
  return c;
}

using PointSet = std::tuple<std::array<int, 3>, int>;  // sorted point ids, triangle

bool three_distinct(const std::array<int, 3>& p) { return p[0] != p[1] && p[1] != p[2] && p[0] != p[2]; }

std::array<int, 3> triangle_points(const TriangleMesh& mesh, const std::vector<int>& pid, std::size_t f) {
  const auto& t = mesh.triangles[f];
  return {pid[static_cast<std::size_t>(t[0])], pid[static_cast<std::size_t>(t[1])],
          pid[static_cast<std::size_t>(t[2])]};
}

// Counts triangle f in the first zero-area class it fits (if any) and keeps
// it as an example.
void classify_degenerate(const TriangleMesh& mesh, std::size_t f, const std::array<int, 3>& p, MeshStats& s) {
  const auto& t = mesh.triangles[f];
  const bool distinct_points = three_distinct(p);
  bool degenerate = true;
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    ++s.repeated_index;
  else if (!distinct_points)
    ++s.repeated_point;
  else if (cgal::exactly_collinear(mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2)))
    ++s.collinear;
  else
    degenerate = false;
  if (degenerate && s.degenerate_examples.size() < MeshStats::kExamples)
    s.degenerate_examples.push_back(static_cast<int>(f));
}

// Distinct undirected edges of the triangle `tri` with points `p`.
void append_edge_uses(const std::array<int, 3>& p, int tri, std::vector<EdgeUse>& uses) {
  const bool distinct_points = three_distinct(p);
  std::array<std::pair<int, int>, 3> edges{{{p[0], p[1]}, {p[1], p[2]}, {p[2], p[0]}}};
  std::vector<std::pair<int, int>> seen;
  for (const auto& [a, b] : edges) {
    if (a == b) continue;
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
    seen.push_back(key);
    uses.push_back({key.first, key.second, distinct_points ? (a < b ? 1 : -1) : 0, tri});
  }
}

// Duplicates: equal point multisets; orientation from the canonical cycle.
// Sorts `by_point_set`; returns the duplicate triangles (every one after the
// first of its point set).
std::vector<int> count_duplicates(const TriangleMesh& mesh, const std::vector<int>& pid,
                                  std::vector<PointSet>& by_point_set, MeshStats& s) {
  std::sort(by_point_set.begin(), by_point_set.end());
  std::vector<int> duplicates;
  for (std::size_t k = 1; k < by_point_set.size(); ++k) {
    const auto& [points, tri] = by_point_set[k];
    std::size_t first = k;
    while (first > 0 && std::get<0>(by_point_set[first - 1]) == points) --first;
    if (first == k) continue;
    ++s.duplicate_triangles;
    duplicates.push_back(tri);
    if (s.duplicate_examples.size() < MeshStats::kExamples) s.duplicate_examples.push_back(tri);
    const int original = std::get<1>(by_point_set[first]);
    const bool distinct = points[0] != points[1] && points[1] != points[2];
    if (distinct) {
      const auto oriented = [&](int f) {
        return canonical_cycle(triangle_points(mesh, pid, static_cast<std::size_t>(f)));
      };
      if (oriented(original) != oriented(tri)) ++s.flipped_duplicates;
    }
  }
  std::sort(s.duplicate_examples.begin(), s.duplicate_examples.end());
  return duplicates;
}

// Edge topology from the uses, of the whole soup and of the soup without
// its `duplicates`.
void count_topology(std::vector<EdgeUse>& uses, std::size_t triangles, const std::vector<int>& duplicates,
                    MeshStats& s) {
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
    return std::tie(a.lo, a.hi, a.triangle) < std::tie(b.lo, b.hi, b.triangle);
  });
  const EdgeCounts all = count_edges(uses, triangles, {});
  s.edges = all.edges;
  s.boundary_edges = all.boundary;
  s.non_manifold_edges = all.non_manifold;
  s.inconsistent_edges = all.inconsistent;
  s.components = all.components;
  s.closed = all.closed();
  s.consistently_oriented = s.inconsistent_edges == 0;
  if (s.duplicate_triangles > 0) {
    std::vector<char> skip(triangles, 0);
    for (int f : duplicates) skip[static_cast<std::size_t>(f)] = 1;
    s.closed_without_duplicates = count_edges(uses, triangles, skip).closed();
  } else {
    s.closed_without_duplicates = s.closed;
  }
}

}  // namespace

MeshStats mesh_stats(const TriangleMesh& mesh) {
  MeshStats s;
  s.vertices = mesh.vertices.size();
  s.triangles = mesh.triangles.size();
  s.bounds = bounds_of(mesh);
  const std::vector<int> pid = point_ids(mesh, s.distinct_points);

  std::vector<char> used(mesh.vertices.size(), 0);
  std::vector<PointSet> by_point_set;
  std::vector<EdgeUse> uses;
  uses.reserve(3 * mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const int tri = static_cast<int>(f);
    for (int k : mesh.triangles[f]) used[static_cast<std::size_t>(k)] = 1;
    const std::array<int, 3> p = triangle_points(mesh, pid, f);
    classify_degenerate(mesh, f, p, s);
    std::array<int, 3> sorted = p;
    std::sort(sorted.begin(), sorted.end());
    by_point_set.emplace_back(sorted, tri);
    append_edge_uses(p, tri, uses);
  }
  s.unreferenced_vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));

  const std::vector<int> duplicates = count_duplicates(mesh, pid, by_point_set, s);
  count_topology(uses, mesh.triangles.size(), duplicates, s);
  return s;
}

}  // namespace rrrt::geometry

#include "geometry/cgal/soup_topology.h"
#include "geometry/huge_pages.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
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

std::int32_t point_of(const std::vector<std::int32_t>& canon, int v) { return canon[static_cast<std::size_t>(v)]; }

// Components: triangles sharing a point are united; the components are
// numbered in order of first appearance, each represented by the first
// corner of its first triangle.
void number_components(const TriangleMesh& mesh, const std::vector<std::int32_t>& canon, SoupTopology& topo) {
  const std::size_t nf = mesh.triangles.size();
  UnionFind uf(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    uf.unite(point_of(canon, t[0]), point_of(canon, t[1]));
    uf.unite(point_of(canon, t[0]), point_of(canon, t[2]));
  }
  std::vector<std::int32_t> root_to_component(mesh.vertices.size(), -1);
  topo.component.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const std::int32_t root = uf.find(point_of(canon, mesh.triangles[f][0]));
    auto& c = root_to_component[static_cast<std::size_t>(root)];
    if (c < 0) {
      c = static_cast<std::int32_t>(topo.representative.size());
      topo.representative.push_back(mesh.triangles[f][0]);
    }
    topo.component[f] = c;
  }
}

// A face: the triangles with one set of three distinct points.
struct Face {
  std::array<std::int32_t, 3> key;  // the sorted point ids
  std::int32_t rep;                 // first triangle of the group
  std::int8_t rep_parity;
  std::int8_t fixed;  // +1 / -1 single-sided orientation, 0 double-sided
  std::int32_t comp;
};

// Faces: triangles with three distinct points, grouped by point set. The
// key is the sorted triple; parity +1 when the triangle runs k0->k1->k2.
std::vector<Face> group_faces(const TriangleMesh& mesh, const std::vector<std::int32_t>& canon,
                              const std::vector<std::int32_t>& component) {
  struct Tri {
    std::array<std::int32_t, 3> key;
    std::int8_t parity;
    std::int32_t index;
  };
  std::vector<Tri> tris;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::array<std::int32_t, 3> v = {point_of(canon, mesh.triangles[f][0]), point_of(canon, mesh.triangles[f][1]),
                                           point_of(canon, mesh.triangles[f][2])};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
    std::array<std::int32_t, 3> k = v;
    std::sort(k.begin(), k.end());
    // (v0, v1, v2) is a rotation of (k0, k1, k2) exactly when it is even.
    const bool even =
        (v[0] == k[0] && v[1] == k[1]) || (v[0] == k[1] && v[1] == k[2]) || (v[0] == k[2] && v[1] == k[0]);
    tris.push_back({k, static_cast<std::int8_t>(even ? 1 : -1), static_cast<std::int32_t>(f)});
  }
  std::sort(tris.begin(), tris.end(),
            [](const Tri& a, const Tri& b) { return std::tie(a.key, a.index) < std::tie(b.key, b.index); });
  std::vector<Face> faces;
  for (std::size_t i = 0; i < tris.size();) {
    std::size_t j = i;
    bool pos = false, neg = false;
    while (j < tris.size() && tris[j].key == tris[i].key) {
      (tris[j].parity > 0 ? pos : neg) = true;
      ++j;
    }
    faces.push_back({tris[i].key, tris[i].index, tris[i].parity,
                     static_cast<std::int8_t>(pos && neg ? 0 : (pos ? 1 : -1)),
                     component[static_cast<std::size_t>(tris[i].index)]});
    i = j;
  }
  return faces;
}

struct Link {
  std::int32_t other;
  std::int8_t sign;  // o_other = sign * o_this keeps the shared edge consistent
};

// How the faces meet along their edges, per component and per face.
struct FaceAdjacency {
  std::vector<std::uint8_t> broken;      // per component: an edge not shared by exactly two faces
  std::vector<std::uint8_t> has_faces;   // per component
  std::vector<std::vector<Link>> links;  // per face: its neighbours across manifold edges
};

// Edges of faces; with orientation +1 a face runs k0->k1, k1->k2, k2->k0,
// so its edge (lo, hi) has base direction +1, +1, -1.
FaceAdjacency link_faces(const std::vector<Face>& faces, std::size_t nc) {
  struct Edge {
    std::int32_t lo, hi, face;
    std::int8_t dir;
  };
  std::vector<Edge> edges;
  reserve_huge(edges, 3 * faces.size());
  for (std::size_t g = 0; g < faces.size(); ++g) {
    const auto& k = faces[g].key;
    const auto gi = static_cast<std::int32_t>(g);
    edges.push_back({k[0], k[1], gi, 1});
    edges.push_back({k[1], k[2], gi, 1});
    edges.push_back({k[0], k[2], gi, -1});
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& a, const Edge& b) { return std::tie(a.lo, a.hi, a.face) < std::tie(b.lo, b.hi, b.face); });
  FaceAdjacency adj;
  adj.broken.assign(nc, 0);
  adj.has_faces.assign(nc, 0);
  for (const auto& f : faces) adj.has_faces[static_cast<std::size_t>(f.comp)] = 1;
  adj.links.resize(faces.size());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    if (j - i != 2) {
      for (std::size_t e = i; e < j; ++e)
        adj.broken[static_cast<std::size_t>(faces[static_cast<std::size_t>(edges[e].face)].comp)] = 1;
    } else {
      // Opposite traversal: o_g b_g = -o_h b_h, so o_h = -b_g b_h o_g.
      const auto sign = static_cast<std::int8_t>(-edges[i].dir * edges[i + 1].dir);
      adj.links[static_cast<std::size_t>(edges[i].face)].push_back({edges[i + 1].face, sign});
      adj.links[static_cast<std::size_t>(edges[i + 1].face)].push_back({edges[i].face, sign});
    }
    i = j;
  }
  return adj;
}

// Orients the edge-connected shell of face `start` (orientation +1) across
// the links, breadth first, into `shell`; false when a link contradicts an
// orientation already given (the shell is not orientable).
bool spread_orientation(std::size_t start, const std::vector<std::vector<Link>>& links,
                        std::vector<std::int8_t>& orient, std::vector<std::int32_t>& shell) {
  shell.assign(1, static_cast<std::int32_t>(start));
  orient[start] = 1;
  bool ok = true;
  for (std::size_t q = 0; q < shell.size() && ok; ++q) {
    const auto g = static_cast<std::size_t>(shell[q]);
    for (const Link& l : links[g]) {
      const auto want = static_cast<std::int8_t>(l.sign * orient[g]);
      auto& o = orient[static_cast<std::size_t>(l.other)];
      if (o == 0) {
        o = want;
        shell.push_back(l.other);
      } else if (o != want) {
        ok = false;  // not orientable
        break;
      }
    }
  }
  return ok;
}

// How a shell's orientation compares with its single-sided faces', and its
// signed volume (times 6) in that orientation.
struct ShellVotes {
  int agree = 0, disagree = 0;
  double volume6 = 0;
};

ShellVotes shell_votes(const TriangleMesh& mesh, const std::vector<Face>& faces, const std::vector<std::int8_t>& orient,
                       const std::vector<std::int32_t>& shell) {
  ShellVotes v;
  for (std::int32_t g : shell) {
    const Face& f = faces[static_cast<std::size_t>(g)];
    if (f.fixed != 0) (f.fixed == orient[static_cast<std::size_t>(g)] ? v.agree : v.disagree)++;
    const auto& a = mesh.vertices[static_cast<std::size_t>(f.key[0])];
    const auto& b = mesh.vertices[static_cast<std::size_t>(f.key[1])];
    const auto& c = mesh.vertices[static_cast<std::size_t>(f.key[2])];
    v.volume6 += orient[static_cast<std::size_t>(g)] * a.dot(b.cross(c));
  }
  return v;
}

// Orient each edge-connected shell of the unbroken components: as its
// single-sided faces are, else outward (positive volume). A shell that
// cannot be oriented, or whose single-sided faces disagree, breaks its
// component.
std::vector<std::int8_t> orient_shells(const TriangleMesh& mesh, const std::vector<Face>& faces, FaceAdjacency& adj) {
  std::vector<std::int8_t> orient(faces.size(), 0);
  std::vector<std::int32_t> shell;
  for (std::size_t start = 0; start < faces.size(); ++start) {
    const auto comp = static_cast<std::size_t>(faces[start].comp);
    if (adj.broken[comp] || orient[start] != 0) continue;
    const bool ok = spread_orientation(start, adj.links, orient, shell);
    const ShellVotes v = shell_votes(mesh, faces, orient, shell);
    if (!ok || (v.agree > 0 && v.disagree > 0)) {
      adj.broken[comp] = 1;
      continue;
    }
    if (v.disagree > 0 || (v.agree == 0 && v.volume6 < 0))
      for (std::int32_t g : shell)
        orient[static_cast<std::size_t>(g)] = static_cast<std::int8_t>(-orient[static_cast<std::size_t>(g)]);
  }
  return orient;
}

}  // namespace

SoupTopology analyze_soup(const TriangleMesh& mesh) {
  SoupTopology topo;
  const std::vector<std::int32_t> canon = canonical_vertices(mesh);
  number_components(mesh, canon, topo);
  const std::size_t nc = topo.representative.size();
  topo.winding_weight.assign(mesh.triangles.size(), 0);
  topo.closed.assign(nc, 0);

  const std::vector<Face> faces = group_faces(mesh, canon, topo.component);
  FaceAdjacency adj = link_faces(faces, nc);
  const std::vector<std::int8_t> orient = orient_shells(mesh, faces, adj);
  for (std::size_t c = 0; c < nc; ++c) topo.closed[c] = adj.has_faces[c] && !adj.broken[c];
  for (std::size_t g = 0; g < faces.size(); ++g) {
    const Face& f = faces[g];
    if (!topo.closed[static_cast<std::size_t>(f.comp)]) continue;
    topo.winding_weight[static_cast<std::size_t>(f.rep)] = static_cast<std::int8_t>(orient[g] * f.rep_parity);
  }
  return topo;
}

}  // namespace rrrt::geometry::cgal

#include "datasets/mesh_builders.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace rrrt::datasets {

using geometry::TriangleMesh;

int MeshBuilder::vertex(const Eigen::Vector3d& p) {
  mesh_.vertices.push_back(p);
  return static_cast<int>(mesh_.vertices.size()) - 1;
}

std::vector<int> MeshBuilder::vertices(const std::vector<Eigen::Vector3d>& points) {
  std::vector<int> ids;
  ids.reserve(points.size());
  for (const auto& p : points) ids.push_back(vertex(p));
  return ids;
}

void MeshBuilder::triangle(int a, int b, int c) { mesh_.triangles.push_back({a, b, c}); }

void MeshBuilder::quad(int a, int b, int c, int d) {
  triangle(a, b, c);
  triangle(a, c, d);
}

void MeshBuilder::strip(const std::vector<int>& a, const std::vector<int>& b, bool closed) {
  if (a.size() != b.size()) throw std::invalid_argument("MeshBuilder::strip: loops of different length");
  const std::size_t n = a.size();
  const std::size_t count = closed ? n : n - 1;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t j = (i + 1) % n;
    quad(a[i], a[j], b[j], b[i]);
  }
}

void MeshBuilder::append(const TriangleMesh& other) { geometry::append_mesh(mesh_, other); }

namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

double signed_area(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % polygon.size()];
    area += p.x() * q.y() - q.x() * p.y();
  }
  return area / 2;
}

// Closed triangle test (points on the boundary count as inside), for a
// counter-clockwise triangle abc.
bool in_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const Eigen::Vector2d& c) {
  return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

}  // namespace

std::vector<TriangleMesh::Triangle> triangulate_polygon(const std::vector<Eigen::Vector2d>& polygon) {
  if (polygon.size() < 3) throw std::invalid_argument("triangulate_polygon: fewer than 3 vertices");
  std::vector<int> ring;
  for (std::size_t i = 0; i < polygon.size(); ++i) ring.push_back(static_cast<int>(i));
  if (signed_area(polygon) < 0) ring.assign(ring.rbegin(), ring.rend());

  std::vector<TriangleMesh::Triangle> out;
  while (ring.size() > 3) {
    bool clipped = false;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const int ia = ring[(i + n - 1) % n], ib = ring[i], ic = ring[(i + 1) % n];
      const auto &a = polygon[ia], &b = polygon[ib], &c = polygon[ic];
      if (cross2(a, b, c) <= 0) continue;  // reflex or collinear: not an ear
      bool empty = true;
      for (int other : ring) {
        if (other == ia || other == ib || other == ic) continue;
        if (in_triangle(polygon[other], a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({ia, ib, ic});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) throw std::invalid_argument("triangulate_polygon: no ear found (polygon not simple)");
  }
  if (cross2(polygon[ring[0]], polygon[ring[1]], polygon[ring[2]]) <= 0)
    throw std::invalid_argument("triangulate_polygon: degenerate last triangle");
  out.push_back({ring[0], ring[1], ring[2]});
  return out;
}

TriangleMesh extrude_polygon(const std::vector<Eigen::Vector2d>& outline, double z0, double z1,
                             const std::string& name) {
  if (!(z0 < z1)) throw std::invalid_argument("extrude_polygon: need z0 < z1");
  std::vector<Eigen::Vector2d> ccw = outline;
  if (signed_area(ccw) < 0) ccw.assign(outline.rbegin(), outline.rend());
  const auto caps = triangulate_polygon(ccw);

  MeshBuilder b(name);
  std::vector<int> bottom, top;
  for (const auto& p : ccw) bottom.push_back(b.vertex({p.x(), p.y(), z0}));
  for (const auto& p : ccw) top.push_back(b.vertex({p.x(), p.y(), z1}));
  for (const auto& t : caps) {
    b.triangle(top[t[0]], top[t[1]], top[t[2]]);           // faces +z
    b.triangle(bottom[t[0]], bottom[t[2]], bottom[t[1]]);  // faces -z
  }
  // Counter-clockwise outline: the interior is on the left of each edge, so
  // (edge, +z) spans an outward-facing quad.
  b.strip(bottom, top, true);
  return b.take();
}

TriangleMesh cell_solid(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& zs,
                        const std::function<bool(int, int, int)>& filled, const std::string& name) {
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1,
            nz = static_cast<int>(zs.size()) - 1;
  if (nx < 1 || ny < 1 || nz < 1) throw std::invalid_argument("cell_solid: need at least 2 grid lines per axis");
  const auto solid = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && filled(i, j, k);
  };
  MeshBuilder b(name);
  std::map<std::array<int, 3>, int> ids;  // grid corner -> vertex, created on first use (deterministic order)
  const auto v = [&](int i, int j, int k) {
    const std::array<int, 3> key{i, j, k};
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    const int id =
        b.vertex({xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)], zs[static_cast<std::size_t>(k)]});
    ids.emplace(key, id);
    return id;
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!solid(i, j, k)) continue;
        if (!solid(i + 1, j, k)) b.quad(v(i + 1, j, k), v(i + 1, j + 1, k), v(i + 1, j + 1, k + 1), v(i + 1, j, k + 1));
        if (!solid(i - 1, j, k)) b.quad(v(i, j, k), v(i, j, k + 1), v(i, j + 1, k + 1), v(i, j + 1, k));
        if (!solid(i, j + 1, k)) b.quad(v(i, j + 1, k), v(i, j + 1, k + 1), v(i + 1, j + 1, k + 1), v(i + 1, j + 1, k));
        if (!solid(i, j - 1, k)) b.quad(v(i, j, k), v(i + 1, j, k), v(i + 1, j, k + 1), v(i, j, k + 1));
        if (!solid(i, j, k + 1)) b.quad(v(i, j, k + 1), v(i + 1, j, k + 1), v(i + 1, j + 1, k + 1), v(i, j + 1, k + 1));
        if (!solid(i, j, k - 1)) b.quad(v(i, j, k), v(i, j + 1, k), v(i + 1, j + 1, k), v(i + 1, j, k));
      }
  return b.take();
}

std::vector<double> grid_lines(double a, double b, int n) {
  if (n < 1) throw std::invalid_argument("grid_lines: need n >= 1");
  std::vector<double> out;
  for (int i = 0; i <= n; ++i) out.push_back(i == n ? b : a + (b - a) * i / n);
  return out;
}

TriangleMesh torus(double major_radius, double minor_radius, int n_major, int n_minor, const geometry::Pose& frame,
                   const std::string& name) {
  if (!(minor_radius > 0 && minor_radius < major_radius) || n_major < 3 || n_minor < 3)
    throw std::invalid_argument("torus: need 0 < r < R and at least 3 segments each way");
  const double pi = std::acos(-1.0);
  MeshBuilder b(name);
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(n_major));
  for (int i = 0; i < n_major; ++i) {
    const double u = 2 * pi * i / n_major;
    for (int j = 0; j < n_minor; ++j) {
      const double w = 2 * pi * j / n_minor;
      const double rho = major_radius + minor_radius * std::cos(w);
      const Eigen::Vector3d local(rho * std::cos(u), rho * std::sin(u), minor_radius * std::sin(w));
      grid[static_cast<std::size_t>(i)].push_back(b.vertex(frame.apply(local)));
    }
  }
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const auto& g0 = grid[static_cast<std::size_t>(i)];
      const auto& g1 = grid[static_cast<std::size_t>((i + 1) % n_major)];
      const auto j0 = static_cast<std::size_t>(j), j1 = static_cast<std::size_t>((j + 1) % n_minor);
      b.quad(g0[j0], g1[j0], g1[j1], g0[j1]);  // d/du x d/dv points outward
    }
  return b.take();
}

TriangleMesh tube(const std::vector<Eigen::Vector3d>& centreline, double radius, int n_around,
                  const Eigen::Vector3d& first_normal, const std::string& name, double inner_radius) {
  const std::size_t m = centreline.size();
  if (m < 2 || n_around < 3 || !(radius > 0) || inner_radius < 0 || inner_radius >= radius)
    throw std::invalid_argument("tube: need >= 2 points, >= 3 sides, 0 <= inner_radius < radius");
  std::vector<Eigen::Vector3d> tangent(m - 1);
  for (std::size_t i = 0; i + 1 < m; ++i) {
    const Eigen::Vector3d d = centreline[i + 1] - centreline[i];
    if (d.norm() == 0) throw std::invalid_argument("tube: repeated centreline point");
    tangent[i] = d.normalized();
  }
  Eigen::Vector3d normal = first_normal - first_normal.dot(tangent[0]) * tangent[0];
  if (normal.norm() < 1e-12) throw std::invalid_argument("tube: first_normal parallel to the first segment");
  normal.normalize();
  const Eigen::Vector3d binormal = tangent[0].cross(normal);
  const double pi = std::acos(-1.0);
  // Unit offsets of the polygon's vertices, in the current segment's frame.
  std::vector<Eigen::Vector3d> offset(static_cast<std::size_t>(n_around));
  for (int k = 0; k < n_around; ++k) {
    const double phi = 2 * pi * k / n_around;
    offset[static_cast<std::size_t>(k)] = std::cos(phi) * normal + std::sin(phi) * binormal;
  }
  // Rings: at interior points the polygon lies in the bisecting plane (a
  // mitre joint), where the prisms of both segments meet exactly; the
  // reflection across that plane carries the offsets to the next segment.
  std::vector<std::vector<Eigen::Vector3d>> unit_rings(m);
  for (std::size_t i = 0; i < m; ++i) {
    auto& ring = unit_rings[i];
    if (i == 0 || i + 1 == m) {
      ring = offset;
      continue;
    }
    const Eigen::Vector3d& t0 = tangent[i - 1];
    const Eigen::Vector3d& t1 = tangent[i];
    const Eigen::Vector3d bis = (t0 + t1).normalized();
    const double c = t0.dot(bis);
    if (c < 1e-6) throw std::invalid_argument("tube: centreline turns back on itself");
    for (auto& o : offset) {
      ring.push_back(o - (o.dot(bis) / c) * t0);
      o = o - 2 * o.dot(bis) * bis;
    }
  }

  MeshBuilder b(name);
  const auto make_rings = [&](double r) {
    std::vector<std::vector<int>> rings;
    for (std::size_t i = 0; i < m; ++i) {
      std::vector<int> ids;
      for (const auto& o : unit_rings[i]) ids.push_back(b.vertex(centreline[i] + r * o));
      rings.push_back(std::move(ids));
    }
    return rings;
  };
  const auto outer = make_rings(radius);
  // Polygon order is counter-clockwise seen from +tangent, so (ring i, ring
  // i+1) quads face outward.
  for (std::size_t i = 0; i + 1 < m; ++i) b.strip(outer[i], outer[i + 1], true);
  const std::size_t n = static_cast<std::size_t>(n_around);
  if (inner_radius == 0) {
    const auto& first = outer.front();
    const auto& last = outer.back();
    for (std::size_t k = 1; k + 1 < n; ++k) {
      b.triangle(first[0], first[k + 1], first[k]);  // faces -tangent
      b.triangle(last[0], last[k], last[k + 1]);     // faces +tangent
    }
    return b.take();
  }
  const auto inner = make_rings(inner_radius);
  for (std::size_t i = 0; i + 1 < m; ++i) b.strip(inner[i + 1], inner[i], true);  // faces the axis
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k1 = (k + 1) % n;
    b.quad(outer.front()[k], inner.front()[k], inner.front()[k1], outer.front()[k1]);
    b.quad(outer.back()[k], outer.back()[k1], inner.back()[k1], inner.back()[k]);
  }
  return b.take();
}

TriangleMesh transformed(TriangleMesh mesh, const geometry::Pose& pose) {
  for (auto& p : mesh.vertices) p = pose.apply(p);
  return mesh;
}

MeshCheck check_mesh(const TriangleMesh& mesh) {
  MeshCheck out;
  for (const auto& p : mesh.vertices)
    if (!p.allFinite()) out.finite = false;
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const Eigen::Vector3d &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || (b - a).cross(c - a).squaredNorm() == 0)
      ++out.degenerate_triangles;
    out.signed_volume += a.dot(b.cross(c)) / 6;
    for (int k = 0; k < 3; ++k) ++directed[{t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]}];
  }
  for (const auto& [edge, count] : directed) {
    auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) out.closed_oriented = false;
  }
  if (mesh.triangles.empty()) out.closed_oriented = false;
  return out;
}

}  // namespace rrrt::datasets

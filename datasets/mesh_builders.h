#pragma once
// Mesh-building primitives shared by the procedural benchmark scenes.
//
// Every builder returns a closed, consistently outward-oriented triangle mesh
// with shared vertices (each edge used by exactly two triangles, once in each
// direction), so the exact backend detects it as closed and tests
// containment. Everything is deterministic: no randomness, no hashing of
// pointers; the same arguments give the same vertices and triangles in the
// same order.
#include "geometry/mesh.h"
#include "geometry/pose.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace rrrt::datasets {

/// Accumulates a mesh with explicitly shared vertex indices.
///
/// Orientation convention of quad() and strip(): a quad (a, b, c, d) listed
/// counter-clockwise as seen from outside becomes triangles (a, b, c) and
/// (a, c, d), whose normals (right-hand rule) point outside.
class MeshBuilder {
 public:
  explicit MeshBuilder(std::string name) { mesh_.name = std::move(name); }

  int vertex(const Eigen::Vector3d& p);
  std::vector<int> vertices(const std::vector<Eigen::Vector3d>& points);
  void triangle(int a, int b, int c);
  void quad(int a, int b, int c, int d);
  /// Joins two vertex loops (or open polylines) of equal length with quads
  /// (a[i], a[i+1], b[i+1], b[i]); `closed` also joins the last to the first.
  void strip(const std::vector<int>& a, const std::vector<int>& b, bool closed);
  /// Appends another mesh (its vertices are not shared with ours).
  void append(const geometry::TriangleMesh& other);

  const geometry::TriangleMesh& mesh() const { return mesh_; }
  geometry::TriangleMesh take() { return std::move(mesh_); }

 private:
  geometry::TriangleMesh mesh_;
};

/// Triangulates a simple polygon (ear clipping).
///
/// `polygon`: the vertices in order, counter-clockwise or clockwise, no
/// repeated first vertex, no three consecutive collinear vertices needed but
/// allowed (collinear ears are skipped, so no zero-area triangle is made).
/// Returns #polygon - 2 index triples into `polygon`, counter-clockwise.
/// Throws std::invalid_argument for fewer than 3 vertices or a polygon that
/// is not simple (no ear found): the generators' inputs are fixed, so this is
/// a programming error, not user input.
std::vector<geometry::TriangleMesh::Triangle> triangulate_polygon(const std::vector<Eigen::Vector2d>& polygon);

/// A prism: the simple polygon `outline` (in the x-y plane, either
/// orientation) extruded from z = z0 to z = z1 (z0 < z1), caps triangulated.
/// An n-gon gives 2n side triangles and 2(n - 2) cap triangles: 4n - 4.
geometry::TriangleMesh extrude_polygon(const std::vector<Eigen::Vector2d>& outline, double z0, double z1,
                                       const std::string& name);

/// The boundary of a union of cells of an axis-aligned grid.
///
/// `xs`, `ys`, `zs`: strictly increasing grid lines (at least 2 each); cell
/// (i, j, k) spans [xs[i], xs[i+1]] x [ys[j], ys[j+1]] x [zs[k], zs[k+1]].
/// `filled(i, j, k)` says which cells are solid. Each grid square between a
/// solid and an empty cell (or the outside) becomes two triangles facing the
/// empty side. The result is closed; it is manifold unless two solid cells
/// touch only along an edge or at a corner (the generators avoid that).
geometry::TriangleMesh cell_solid(const std::vector<double>& xs, const std::vector<double>& ys,
                                  const std::vector<double>& zs, const std::function<bool(int, int, int)>& filled,
                                  const std::string& name);

/// `n` + 1 grid lines from a to b, evenly spaced (a and b exactly included).
std::vector<double> grid_lines(double a, double b, int n);

/// A torus around the z axis of `frame` (major radius R to the tube centre,
/// minor radius r < R), as a grid of n_major x n_minor quads (2 n_major
/// n_minor triangles), vertices on the smooth torus at major angles
/// 2 pi i / n_major (from the frame's x axis) and minor angles 2 pi j /
/// n_minor (j = 0: the outer equator, j = n_minor / 2: the inner equator
/// when n_minor is even). Faceting puts the mesh inside the smooth torus
/// except near the inner equator, where the chords of the inner circle lie
/// up to (R - r)(1 - cos(pi / n_major)) closer to the axis.
geometry::TriangleMesh torus(double major_radius, double minor_radius, int n_major, int n_minor,
                             const geometry::Pose& frame, const std::string& name);

/// A tube swept along a polyline centreline.
///
/// `centreline`: >= 2 points, consecutive points distinct. The cross-section
/// is a regular n_around-gon with vertices at distance `radius` from the
/// centreline, in the plane that bisects the two segments at each interior
/// point (so straight runs are exact prisms), carried along by
/// rotation-minimising (parallel-transport) frames starting from
/// `first_normal` (projected to be perpendicular to the first segment); the
/// polygon's first vertex lies along that normal. With inner_radius = 0 the
/// tube is solid and each end is closed by a fan (n_around - 2 triangles);
/// with 0 < inner_radius < radius it is a pipe with an inner wall and flat
/// annular ends. Triangles: solid 2 n_around m + 2 (n_around - 2), pipe
/// 4 n_around (m + 1), m = #centreline - 1 segments. The sweep does not
/// check for self-intersection: keep the bend radius above `radius`.
geometry::TriangleMesh tube(const std::vector<Eigen::Vector3d>& centreline, double radius, int n_around,
                            const Eigen::Vector3d& first_normal, const std::string& name, double inner_radius = 0.0);

/// Applies `pose` to every vertex (x -> R x + t).
geometry::TriangleMesh transformed(geometry::TriangleMesh mesh, const geometry::Pose& pose);

/// Mesh-quality facts the tests check on every generated mesh.
struct MeshCheck {
  bool finite = true;            ///< every coordinate finite
  bool closed_oriented = true;   ///< every directed edge appears once, its reverse once
  int degenerate_triangles = 0;  ///< repeated index or zero area (cross product exactly 0)
  double signed_volume = 0;      ///< > 0 for outward orientation
};
MeshCheck check_mesh(const geometry::TriangleMesh& mesh);

}  // namespace rrrt::datasets

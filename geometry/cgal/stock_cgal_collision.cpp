// StockCgalCollision: CGAL's own
// Rigid_triangle_mesh_collision_detection, a correctness reference and a
// speed baseline. Its own TU: Surface_mesh and PMP are heavy to compile.
// GCC 12 reports a false -Wuse-after-free inside CGAL's reference-counted
// Handle_for_virtual (Aff_transformation_3), inlined here.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif

#include "geometry/cgal/stock_cgal_collision.h"
#include "geometry/cgal/cgal_types.h"
#include "geometry/cgal/rigid_map.h"
#include "geometry/input_error.h"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Rigid_triangle_mesh_collision_detection.h>
#include <CGAL/Surface_mesh.h>

#include <deque>
#include <string>

namespace rrrt::geometry::cgal {

namespace {
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// For soups that are not a valid Surface_mesh as they stand (the shared
// OMPL.app meshes): CGAL's own repair and orientation, which drop degenerate
// and duplicate faces and duplicate non-manifold vertices. Only the stock
// baseline sees this altered mesh.
SurfaceMesh repaired_surface_mesh(const TriangleMesh& mesh) {
  std::vector<Point> points;
  for (const auto& p : mesh.vertices) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : mesh.triangles)
    polygons.push_back(
        {static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2])});
  namespace PMP = CGAL::Polygon_mesh_processing;
  PMP::repair_polygon_soup(points, polygons);
  PMP::orient_polygon_soup(points, polygons);
  SurfaceMesh out;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, out);
  return out;
}

SurfaceMesh to_surface_mesh(const TriangleMesh& mesh, const std::string& what, bool repair) {
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> vs;
  vs.reserve(mesh.vertices.size());
  for (const auto& p : mesh.vertices) vs.push_back(out.add_vertex(Point(p[0], p[1], p[2])));
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const auto n = static_cast<int>(vs.size());
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= n || t[1] >= n || t[2] >= n)
      throw InputError(what + ": triangle " + std::to_string(f) + " has an index out of range");
    if (out.add_face(vs[static_cast<std::size_t>(t[0])], vs[static_cast<std::size_t>(t[1])],
                     vs[static_cast<std::size_t>(t[2])]) == SurfaceMesh::null_face()) {
      if (repair) return repaired_surface_mesh(mesh);
      throw InputError(what + ": triangle " + std::to_string(f) +
                       " cannot be added to a CGAL Surface_mesh (non-manifold or repeated vertex)");
    }
  }
  return out;
}
}  // namespace

struct StockCgalCollision::Impl {
  std::deque<SurfaceMesh> meshes;  // stable addresses: the detector keeps references
  CGAL::Rigid_triangle_mesh_collision_detection<SurfaceMesh> detector;
};

StockCgalCollision::StockCgalCollision(const Scene& scene, bool repair) : impl_(std::make_unique<Impl>()) {
  impl_->meshes.push_back(to_surface_mesh(scene.robot, "robot mesh", repair));
  impl_->detector.add_mesh(impl_->meshes.back());
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    if (scene.obstacles[k].empty()) continue;
    impl_->meshes.push_back(to_surface_mesh(scene.obstacles[k], "obstacle " + std::to_string(k) + " mesh", repair));
    impl_->detector.add_mesh(impl_->meshes.back());
  }
}

StockCgalCollision::~StockCgalCollision() = default;

bool StockCgalCollision::collides(const Pose& pose) {
  if (impl_->meshes.size() < 2) return false;
  const RigidMap map = RigidMap::from_pose(pose);
  const auto& m = map.m;
  const auto& t = map.t;
  impl_->detector.set_transformation(0, Kernel::Aff_transformation_3(m(0, 0), m(0, 1), m(0, 2), t[0], m(1, 0), m(1, 1),
                                                                     m(1, 2), t[1], m(2, 0), m(2, 1), m(2, 2), t[2]));
  return !impl_->detector.get_all_intersections_and_inclusions(0).empty();
}

}  // namespace rrrt::geometry::cgal

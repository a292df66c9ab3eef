#include "geometry/cgal/brute_force_collision.h"

#include "geometry/cgal/exact_shapes.h"
#include "geometry/cgal/rigid_map.h"

namespace rrrt::geometry::cgal {

std::vector<TrianglePair> brute_force_pairs(const Scene& scene, const Pose& pose) {
  const RigidMap map = RigidMap::from_pose(pose);
  auto point = [](const Eigen::Vector3d& p) { return Point(p[0], p[1], p[2]); };
  std::vector<Shape> robot;
  robot.reserve(scene.robot.triangles.size());
  for (std::size_t f = 0; f < scene.robot.triangles.size(); ++f)
    robot.push_back(classify_triangle(point(map.apply(scene.robot.corner(f, 0))),
                                      point(map.apply(scene.robot.corner(f, 1))),
                                      point(map.apply(scene.robot.corner(f, 2)))));
  std::vector<TrianglePair> pairs;
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    const TriangleMesh& mesh = scene.obstacles[k];
    for (std::size_t g = 0; g < mesh.triangles.size(); ++g) {
      const Shape o = classify_triangle(point(mesh.corner(g, 0)), point(mesh.corner(g, 1)), point(mesh.corner(g, 2)));
      for (std::size_t f = 0; f < robot.size(); ++f)
        if (shapes_intersect(robot[f], o))
          pairs.push_back({static_cast<int>(k), static_cast<int>(g), static_cast<int>(f)});
    }
  }
  return pairs;
}

}  // namespace rrrt::geometry::cgal

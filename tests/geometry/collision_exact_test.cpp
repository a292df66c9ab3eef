// Hand-built cases with known exact answers for the exact backend: touching,
// coplanar, tiny gaps, degenerate triangles, containment, far-off coordinates.
#include "geometry/cgal/brute_force_collision.h"
#include "geometry/cgal/cgal_backend.h"
#include "geometry/cgal/stock_cgal_collision.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace rrrt::geometry;
using rrrt::test::box_mesh;
using rrrt::test::triangle_mesh;
using rrrt::test::unit_box;
using V = Eigen::Vector3d;
using Q = Eigen::Quaterniond;

Pose at(double x, double y, double z) { return Pose(V(x, y, z), Q::Identity()); }

Scene scene_of(TriangleMesh robot, std::vector<TriangleMesh> obstacles) {
  Scene s;
  s.robot = std::move(robot);
  s.obstacles = std::move(obstacles);
  return s;
}

bool collides(const Scene& scene, const Pose& pose) {
  CgalBackend b(scene);
  CollisionResult r;
  b.collide(pose, CollisionRequest{}, r);
  EXPECT_EQ(r.status, QueryStatus::Decided);
  EXPECT_EQ(r.guarantee, Guarantee::Exact);
  // Surface answers agree with brute force over all pairs.
  if (!r.by_containment) {
    EXPECT_EQ(r.in_collision, !cgal::brute_force_pairs(scene, pose).empty());
  }
  return r.in_collision;
}

CollisionResult collide(const Scene& scene, const Pose& pose, bool containment = true) {
  CgalBackend b(scene);
  CollisionRequest req;
  req.containment = containment;
  CollisionResult r;
  b.collide(pose, req, r);
  return r;
}

// ---- touching counts as collision; a gap of 1e-12 of the size is free ----

TEST(ExactCollision, VertexTouchingAFace) {
  const Scene s = scene_of(triangle_mesh(V(0, 0, 0), V(1, 0, 1), V(0, 1, 1)), {unit_box()});
  EXPECT_TRUE(collides(s, at(0.5, 0.5, 1)));
  EXPECT_FALSE(collides(s, at(0.5, 0.5, 1 + 1e-12)));
  EXPECT_TRUE(collides(s, at(0.5, 0.5, 1 - 1e-12)));
}

TEST(ExactCollision, EdgeTouchingAnEdge) {
  // Obstacle edge along x, robot edge along y, both through the origin.
  const Scene s = scene_of(triangle_mesh(V(0, -1, 0), V(0, 1, 0), V(0, 0, 1)),
                           {triangle_mesh(V(-1, 0, 0), V(1, 0, 0), V(0, 0, -1))});
  EXPECT_TRUE(collides(s, at(0, 0, 0)));
  EXPECT_FALSE(collides(s, at(0, 0, 1e-12)));
  EXPECT_TRUE(collides(s, at(0.3, 0, 0)));
  EXPECT_FALSE(collides(s, at(1 + 1e-12, 0, 0)));  // past the end of the obstacle edge
  EXPECT_TRUE(collides(s, at(1, 0, 0)));           // end point on end point's edge
}

TEST(ExactCollision, FaceTouchingAFace) {
  const Scene s = scene_of(box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5)), {unit_box()});
  EXPECT_TRUE(collides(s, at(0.5, 0.5, 1.5)));
  EXPECT_FALSE(collides(s, at(0.5, 0.5, 1.5 + 1e-12)));
  EXPECT_TRUE(collides(s, at(1.5, 1.5, 0.5)));  // edge on edge, side by side
  EXPECT_FALSE(collides(s, at(1.5 + 1e-12, 1.5, 0.5)));
  // A large box: 1e-9 gap on size 1000.
  const Scene big =
      scene_of(box_mesh(V(-500, -500, -500), V(500, 500, 500)), {box_mesh(V(0, 0, 0), V(1000, 1000, 1000))});
  EXPECT_TRUE(collides(big, at(500, 500, 1500)));
  EXPECT_FALSE(collides(big, at(500, 500, 1500 + 1e-9)));
}

TEST(ExactCollision, CoplanarTriangles) {
  const Scene s =
      scene_of(triangle_mesh(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)), {triangle_mesh(V(0, 0, 0), V(2, 0, 0), V(0, 2, 0))});
  EXPECT_TRUE(collides(s, at(0.5, 0.5, 0)));  // overlapping in the plane
  EXPECT_FALSE(collides(s, at(2, 2, 0)));     // apart in the plane
  EXPECT_TRUE(collides(s, at(2, 0, 0)));      // vertex on vertex
  EXPECT_FALSE(collides(s, at(2 + 1e-12, 0, 0)));
  EXPECT_FALSE(collides(s, at(0.5, 0.5, 1e-12)));  // parallel planes
  EXPECT_TRUE(collides(s, at(1, 1, 0)));           // vertex on the obstacle's long edge
  EXPECT_FALSE(collides(s, at(1 + 1e-12, 1, 0)));
  // Half turn about z (exact): the robot's long edge lies on the obstacle's.
  EXPECT_TRUE(collides(s, Pose(V(1.5, 1.5, 0), Q(0, 0, 0, 1))));
  EXPECT_FALSE(collides(s, Pose(V(1.5 + 1e-12, 1.5, 0), Q(0, 0, 0, 1))));
}

// ---- degenerate triangles are tested as the sets they are ----

TEST(ExactCollision, ZeroAreaCollinearRobotTriangle) {
  const Scene s = scene_of(triangle_mesh(V(0, 0, -1), V(0, 0, 1), V(0, 0, 0.5)),
                           {triangle_mesh(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0))});
  EXPECT_TRUE(collides(s, at(0.25, 0.25, 0)));
  EXPECT_TRUE(collides(s, at(0.25, 0.25, 1)));  // its end touches
  EXPECT_FALSE(collides(s, at(0.25, 0.25, 1 + 1e-12)));
  EXPECT_FALSE(collides(s, at(2, 2, 0)));
}

TEST(ExactCollision, RepeatedVertexTriangles) {
  // (a, a, b) is the segment ab.
  TriangleMesh needle = triangle_mesh(V(0, 0, -1), V(0, 0, -1), V(0, 0, 1));
  const Scene s = scene_of(needle, {triangle_mesh(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0))});
  EXPECT_TRUE(collides(s, at(0.25, 0.25, 0)));
  EXPECT_FALSE(collides(s, at(0.25, 0.25, 1 + 1e-12)));
  // (p, p, p) is the point p.
  const Scene point =
      scene_of(triangle_mesh(V(0, 0, 0), V(0, 0, 0), V(0, 0, 0)), {triangle_mesh(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0))});
  EXPECT_TRUE(collides(point, at(0.25, 0.25, 0)));
  EXPECT_TRUE(collides(point, at(0.5, 0.5, 0)));  // on the long edge
  EXPECT_FALSE(collides(point, at(0.25, 0.25, 1e-12)));
  EXPECT_FALSE(collides(point, at(0.5 + 1e-12, 0.5, 0)));
}

TEST(ExactCollision, DegenerateAgainstDegenerate) {
  // Two crossing needles (collinear triangles), a point on a needle, two points.
  const TriangleMesh along_x = triangle_mesh(V(-1, 0, 0), V(1, 0, 0), V(0.5, 0, 0));
  const TriangleMesh along_y = triangle_mesh(V(0, -1, 0), V(0, 1, 0), V(0, -1, 0));
  const TriangleMesh dot = triangle_mesh(V(0, 0, 0), V(0, 0, 0), V(0, 0, 0));
  EXPECT_TRUE(collides(scene_of(along_y, {along_x}), at(0.3, 0, 0)));
  EXPECT_FALSE(collides(scene_of(along_y, {along_x}), at(0.3, 0, 1e-12)));
  EXPECT_TRUE(collides(scene_of(dot, {along_x}), at(1, 0, 0)));
  EXPECT_FALSE(collides(scene_of(dot, {along_x}), at(1 + 1e-12, 0, 0)));
  EXPECT_TRUE(collides(scene_of(dot, {dot}), at(0, 0, 0)));
  EXPECT_FALSE(collides(scene_of(dot, {dot}), at(0, 1e-300, 0)));
  // A needle obstacle piercing a robot triangle.
  EXPECT_TRUE(collides(scene_of(triangle_mesh(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)),
                                {triangle_mesh(V(0.2, 0.2, -1), V(0.2, 0.2, 1), V(0.2, 0.2, 0))}),
                       at(0, 0, 0.5)));
}

// ---- containment ----

TEST(ExactCollision, RobotInsideClosedBoxCollides) {
  const Scene s = scene_of(box_mesh(V(-0.1, -0.1, -0.1), V(0.1, 0.1, 0.1)), {unit_box()});
  const CollisionResult r = collide(s, at(0.5, 0.5, 0.5));
  EXPECT_TRUE(r.in_collision);
  EXPECT_TRUE(r.by_containment);
  EXPECT_FALSE(r.robot_contains);
  EXPECT_EQ(r.containing_obstacle, 0);
  EXPECT_TRUE(r.pairs.empty());
  EXPECT_FALSE(collide(s, at(0.5, 0.5, 0.5), /*containment=*/false).in_collision);
  EXPECT_FALSE(collide(s, at(1.5, 0.5, 0.5)).in_collision);
  // An open robot (one triangle) inside counts too: the obstacle is solid.
  const Scene tri = scene_of(triangle_mesh(V(0, 0, 0), V(0.1, 0, 0), V(0, 0.1, 0)), {unit_box()});
  EXPECT_TRUE(collide(tri, at(0.5, 0.5, 0.5)).by_containment);
  // Inward-oriented (still consistent) box: still solid.
  const Scene inward =
      scene_of(box_mesh(V(-0.1, -0.1, -0.1), V(0.1, 0.1, 0.1)), {box_mesh(V(0, 0, 0), V(1, 1, 1), /*inward=*/true)});
  EXPECT_TRUE(collide(inward, at(0.5, 0.5, 0.5)).by_containment);
}

TEST(ExactCollision, RobotInsideOpenSoupBoxIsFree) {
  // Documented: open soups bound nothing, only their surfaces count.
  TriangleMesh open = unit_box();
  open.triangles.resize(10);  // drop the last face (x = 1)
  const Scene s = scene_of(box_mesh(V(-0.1, -0.1, -0.1), V(0.1, 0.1, 0.1)), {open});
  EXPECT_FALSE(collide(s, at(0.5, 0.5, 0.5)).in_collision);
  // Inconsistently oriented (one face flipped): not a closed oriented surface.
  TriangleMesh flipped = unit_box();
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(collide(scene_of(s.robot, {flipped}), at(0.5, 0.5, 0.5)).in_collision);
}

TEST(ExactCollision, SoupBoxWithRepeatedVerticesIsClosed) {
  // Each triangle has its own three vertices (as COLLADA soups do): closed by coordinates.
  TriangleMesh soup;
  const TriangleMesh box = unit_box();
  for (std::size_t f = 0; f < box.triangles.size(); ++f) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(box.corner(f, k));
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  // Plus a dangling degenerate triangle on an edge: ignored for closedness.
  soup.vertices.push_back(V(1, 0, 0));
  soup.triangles.push_back({0, static_cast<int>(soup.vertices.size()) - 1, 0});
  const Scene s = scene_of(box_mesh(V(-0.1, -0.1, -0.1), V(0.1, 0.1, 0.1)), {soup});
  EXPECT_TRUE(collide(s, at(0.5, 0.5, 0.5)).by_containment);
}

TEST(ExactCollision, DoubleSidedClosedMeshesAreSolid) {
  // OMPL.app's meshes write every triangle twice, flipped: still closed.
  auto two_sided = [](TriangleMesh m) {
    const std::size_t n = m.triangles.size();
    for (std::size_t f = 0; f < n; ++f)
      m.triangles.push_back({m.triangles[f][0], m.triangles[f][2], m.triangles[f][1]});
    return m;
  };
  const Scene s = scene_of(two_sided(box_mesh(V(-0.1, -0.1, -0.1), V(0.1, 0.1, 0.1))), {two_sided(unit_box())});
  EXPECT_TRUE(collide(s, at(0.5, 0.5, 0.5)).by_containment);
  EXPECT_FALSE(collide(s, at(1.5, 0.5, 0.5)).in_collision);
  const Scene big_robot = scene_of(two_sided(box_mesh(V(-2, -2, -2), V(2, 2, 2))), {two_sided(unit_box())});
  EXPECT_TRUE(collide(big_robot, at(0.5, 0.5, 0.5)).robot_contains);
}

TEST(ExactCollision, ObstacleInsideClosedRobotCollides) {
  const Scene s = scene_of(box_mesh(V(-2, -2, -2), V(2, 2, 2)), {unit_box()});
  const CollisionResult r = collide(s, at(0.5, 0.5, 0.5));
  EXPECT_TRUE(r.in_collision);
  EXPECT_TRUE(r.by_containment);
  EXPECT_TRUE(r.robot_contains);
  EXPECT_EQ(r.containing_obstacle, 0);
  // An open obstacle (one triangle) inside the closed robot, too.
  const Scene tri = scene_of(box_mesh(V(-2, -2, -2), V(2, 2, 2)), {triangle_mesh(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0))});
  EXPECT_TRUE(collide(tri, Pose(V(0.1, 0.2, 0.3), Q(Eigen::AngleAxisd(0.3, V(1, 1, 0).normalized())))).in_collision);
  EXPECT_FALSE(collide(tri, at(10, 0, 0)).in_collision);
}

TEST(ExactCollision, HollowBoxCavityIsFreeItsWallIsNot) {
  // Outer shell outward, inner shell inward: a solid with a cavity.
  TriangleMesh hollow = box_mesh(V(0, 0, 0), V(3, 3, 3));
  append_mesh(hollow, box_mesh(V(1, 1, 1), V(2, 2, 2), /*inward=*/true));
  const TriangleMesh robot = box_mesh(V(-0.1, -0.1, -0.1), V(0.1, 0.1, 0.1));
  EXPECT_FALSE(collide(scene_of(robot, {hollow}), at(1.5, 1.5, 1.5)).in_collision);
  EXPECT_TRUE(collide(scene_of(robot, {hollow}), at(0.5, 0.5, 0.5)).by_containment);
  EXPECT_FALSE(collide(scene_of(robot, {hollow}), at(3.5, 0.5, 0.5)).in_collision);
}

TEST(ExactCollision, OverlappingClosedBoxesInOneMesh) {
  TriangleMesh two = box_mesh(V(0, 0, 0), V(2, 1, 1));
  append_mesh(two, box_mesh(V(1, 0.2, 0.2), V(3, 0.8, 0.8)));
  const TriangleMesh robot = box_mesh(V(-0.05, -0.05, -0.05), V(0.05, 0.05, 0.05));
  EXPECT_TRUE(collide(scene_of(robot, {two}), at(1.5, 0.5, 0.5)).by_containment);  // in both
  EXPECT_TRUE(collide(scene_of(robot, {two}), at(0.5, 0.5, 0.5)).by_containment);  // in the first
  EXPECT_TRUE(collide(scene_of(robot, {two}), at(2.5, 0.5, 0.5)).by_containment);  // in the second
}

TEST(ExactCollision, EveryRobotComponentIsChecked) {
  TriangleMesh robot = box_mesh(V(10, 10, 10), V(10.1, 10.1, 10.1));  // far away part
  append_mesh(robot, box_mesh(V(0.4, 0.4, 0.4), V(0.6, 0.6, 0.6)));   // inside the box
  EXPECT_TRUE(collide(scene_of(robot, {unit_box()}), at(0, 0, 0)).by_containment);
}

// ---- far-off coordinates ----

TEST(ExactCollision, MillionOffsetTouchingAndGaps) {
  const V off(1e6, 1e6, 1e6);
  const Scene s = scene_of(box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5)), {box_mesh(off, off + V(1, 1, 1))});
  EXPECT_TRUE(collides(s, at(1e6 + 0.5, 1e6 + 0.5, 1e6 + 1.5)));  // face on face, exactly
  EXPECT_FALSE(collides(s, at(1e6 + 0.5, 1e6 + 0.5, 1e6 + 1.5 + 1e-9)));
  const Scene inside = scene_of(box_mesh(V(-0.1, -0.1, -0.1), V(0.1, 0.1, 0.1)), {box_mesh(off, off + V(1, 1, 1))});
  EXPECT_TRUE(collide(inside, at(1e6 + 0.5, 1e6 + 0.5, 1e6 + 0.5)).by_containment);
}

TEST(ExactCollision, AllPairsAreRealPairs) {
  const Scene s = scene_of(rrrt::test::torus_mesh(1, 0.3, 16, 8), {rrrt::test::torus_mesh(1, 0.3, 16, 8)});
  const Pose pose(V(0.5, 0.1, 0.05), Q(Eigen::AngleAxisd(0.2, V(1, 0, 0))));
  CgalBackend b(s);
  CollisionRequest req;
  req.first_hit_only = false;
  req.max_pairs = 100000;
  CollisionResult r;
  b.collide(pose, req, r);
  auto key = [](const TrianglePair& p) { return std::make_tuple(p.obstacle, p.obstacle_triangle, p.robot_triangle); };
  std::vector<std::tuple<int, int, int>> got, want;
  for (const auto& p : r.pairs) got.push_back(key(p));
  for (const auto& p : cgal::brute_force_pairs(s, pose)) want.push_back(key(p));
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  ASSERT_FALSE(want.empty());
  EXPECT_EQ(got, want);
}

}  // namespace

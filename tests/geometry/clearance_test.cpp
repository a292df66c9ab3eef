// The exact backend's certification query ("is every robot point farther
// than its required clearance?") against exact ground truth.
#include "geometry/collision_backend.h"
#include "geometry/exact_reference.h"
#include "geometry/triangle_distance.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using namespace rrrt::geometry;
using V = Eigen::Vector3d;

Scene random_scene(std::mt19937& rng) {
  Scene scene;
  scene.robot = rrrt::test::random_soup(rng, 20, 1.0);
  for (auto& v : scene.robot.vertices) v -= V(0.5, 0.5, 0.5);  // body origin inside the robot
  scene.obstacles.push_back(rrrt::test::random_soup(rng, 40, 6.0));
  return scene;
}

ClearanceResult clearance(const CollisionBackend& backend, const Pose& pose, double translation, double angular = 0,
                          const V& axis = V::UnitZ()) {
  ClearanceRequest request;
  request.translation = translation;
  request.angular = angular;
  request.axis = axis;
  ClearanceResult result;
  backend.clearance(pose, request, result);
  return result;
}

// Distance of a world point to the obstacle soup, brute force in double.
double point_distance(const Scene& scene, const V& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& mesh : scene.obstacles)
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      const TriangleCorners t{mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2)};
      best = std::min(best, (closest_point_on_triangle(x, t) - x).norm());
    }
  return best;
}

TEST(Clearance, AgreesWithTheExactDistanceOnRandomSoups) {
  std::mt19937 rng(5);
  int clear_cases = 0, short_cases = 0, colliding = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Scene scene = random_scene(rng);
    const auto backend = make_collision_backend("cgal", scene);
    ASSERT_TRUE(backend->capabilities().clearance);
    for (int k = 0; k < 15; ++k) {
      const Pose pose = rrrt::test::random_pose(rng, 0.0, 6.0);
      const ExactReference truth = exact_reference(scene, pose, /*containment=*/false);
      // Zero clearance asks "are the surfaces apart?": exactly the collision answer.
      const ClearanceResult zero = clearance(*backend, pose, 0);
      EXPECT_EQ(zero.clear, !truth.in_collision) << trial << "/" << k;
      EXPECT_EQ(zero.in_collision, truth.in_collision) << trial << "/" << k;
      if (truth.in_collision) {
        ++colliding;
        EXPECT_FALSE(clearance(*backend, pose, 1e-3).clear);
        continue;
      }
      const double d = std::sqrt(truth.squared_distance);
      for (const double f : {0.25, 0.99, 1.01, 3.0}) {
        const ClearanceResult r = clearance(*backend, pose, f * d);
        EXPECT_EQ(r.clear, f < 1) << trial << "/" << k << " r = " << f << " d";
        EXPECT_FALSE(r.in_collision);
        if (r.clear) {
          ++clear_cases;
          EXPECT_GE(r.reach, 1.0);
          EXPECT_LE(r.reach * f * d, d * (1 + 1e-9)) << "the reach never claims more than the distance";
        } else {
          ++short_cases;
          EXPECT_LT(r.pair_distance, f * d * (1 + 1e-8));
          EXPECT_GE(r.pair_distance, d * (1 - 1e-9));
        }
      }
    }
  }
  EXPECT_GT(clear_cases, 40);
  EXPECT_GT(short_cases, 40);
  EXPECT_GT(colliding, 10);
}

TEST(Clearance, ClearAnswersHoldAtEveryRobotVertexWithItsOwnRequirement) {
  std::mt19937 rng(9);
  int clear_cases = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Scene scene = random_scene(rng);
    const auto backend = make_collision_backend("cgal", scene);
    for (int k = 0; k < 20; ++k) {
      const Pose pose = rrrt::test::random_pose(rng, 0.0, 6.0);
      const V axis = rrrt::test::random_pose(rng, 0, 0).rotation * V::UnitX();
      const double translation = 0.02, angular = 0.1;
      const ClearanceResult r = clearance(*backend, pose, translation, angular, axis);
      if (!r.clear) continue;
      ++clear_cases;
      for (const V& p : scene.robot.vertices) {
        const double need = r.reach * (translation + angular * axis.cross(p).norm());
        EXPECT_GT(point_distance(scene, pose.apply(p)), need * (1 - 1e-9)) << trial << "/" << k;
      }
    }
  }
  EXPECT_GT(clear_cases, 10);
}

TEST(Clearance, RequirementGrowsWithTheDistanceFromTheAxis) {
  // A rod along x, 10 long; a block 0.3 above its tip and one 0.3 above its middle.
  Scene scene;
  scene.robot = rrrt::test::box_mesh(V(-5, -0.05, -0.05), V(5, 0.05, 0.05));
  scene.obstacles.push_back(rrrt::test::box_mesh(V(4.5, -0.5, 0.35), V(5.5, 0.5, 1)));
  const auto backend = make_collision_backend("cgal", scene);
  // Rotation about z sweeps the tip by 5 per radian: 0.05 rad needs 0.25 < 0.3.
  EXPECT_TRUE(clearance(*backend, Pose(), 0, 0.05, V::UnitZ()).clear);
  EXPECT_FALSE(clearance(*backend, Pose(), 0, 0.07, V::UnitZ()).clear);
  // About the x axis the rod's points stay within 0.071 of the axis.
  EXPECT_TRUE(clearance(*backend, Pose(), 0, 3.0, V::UnitX()).clear);
}

TEST(Clearance, SlidingAlongAFaceIsClearByTheSeparatingPlane) {
  // A unit cube 1e-3 above a large floor: a translation of 5 along the floor
  // keeps it clear (no motion along the floor's normal), 2e-3 toward it does not.
  Scene scene;
  scene.robot = rrrt::test::box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  scene.obstacles.push_back(rrrt::test::box_mesh(V(-50, -50, -1), V(50, 50, -0.501)));
  const auto backend = make_collision_backend("cgal", scene);
  auto sweeping = [&](const V& sweep) {
    ClearanceRequest request;
    request.translation = 1e-12;
    request.sweep = sweep;
    ClearanceResult r;
    backend->clearance(Pose(), request, r);
    return r;
  };
  const ClearanceResult along = sweeping(V(5, 3, 0));
  EXPECT_TRUE(along.clear);
  EXPECT_GE(along.reach, 1.0);
  EXPECT_TRUE(sweeping(V(0, 0, 0.9e-3)).clear);
  const ClearanceResult toward = sweeping(V(0, 0, 1.1e-3));
  EXPECT_FALSE(toward.clear);
  EXPECT_FALSE(toward.in_collision);
  EXPECT_NEAR(toward.pair_distance, 1e-3, 1e-12);
}

TEST(Clearance, FclHasNoClearanceQuery) {
  Scene scene;
  scene.robot = rrrt::test::unit_box();
  scene.obstacles.push_back(rrrt::test::box_mesh(V(3, 3, 3), V(4, 4, 4)));
  const auto fcl = make_collision_backend("fcl", scene);
  EXPECT_FALSE(fcl->capabilities().clearance);
  ClearanceResult r;
  EXPECT_THROW(fcl->clearance(Pose(), ClearanceRequest{}, r), std::logic_error);
}

}  // namespace

// The Bullet backend against the exact one: the same answers far from
// contact, and a near-touching pose it gets wrong (kept as a regression case).
#include "geometry/cgal/cgal_backend.h"
#include "geometry/collision_backend.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <array>
#include <random>

namespace {

using namespace rrrt::geometry;
using rrrt::test::box_mesh;
using V = Eigen::Vector3d;

// Far from contact: a free pose whose exact clearance exceeds kMargin, or a
// colliding pose that stays colliding (exactly) when the robot is moved by
// kMargin along any of the 26 directions to the corners, edge midpoints and
// face centres of a cube: its penetration is deeper than kMargin there. The
// scenes span about 6 units.
constexpr double kMargin = 1e-6;

Scene torus_scene() {
  Scene s;
  s.robot = rrrt::test::torus_mesh(1.0, 0.3, 24, 12);
  s.obstacles.push_back(rrrt::test::torus_mesh(1.0, 0.3, 24, 12));
  s.obstacles.push_back(box_mesh(V(-3, -3, -0.2), V(3, 3, -0.1)));
  return s;
}

bool deeply_colliding(const CollisionBackend& exact, const Pose& pose) {
  if (!exact.in_collision(pose)) return false;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        const Pose moved(pose.translation + kMargin * V(x, y, z).normalized(), pose.rotation);
        if (!exact.in_collision(moved)) return false;
      }
  return true;
}

TEST(BulletBackend, AgreesWithExactFarFromContact) {
  const Scene scene = torus_scene();
  const auto exact = make_cgal_backend(scene);
  const auto bullet = make_collision_backend("bullet", scene);
  std::mt19937 rng(11);
  int free_far = 0, colliding_deep = 0;
  for (int i = 0; i < 300; ++i) {
    const Pose pose = rrrt::test::random_pose(rng, -2.0, 2.0);
    const bool collides = exact->in_collision(pose);
    DistanceResult d;
    if (!collides) exact->distance(pose, DistanceRequest{}, d);
    const bool far_free = !collides && d.distance > kMargin;
    const bool deep = collides && deeply_colliding(*exact, pose);
    if (!far_free && !deep) continue;
    free_far += far_free;
    colliding_deep += deep;
    EXPECT_EQ(bullet->in_collision(pose), collides) << "pose " << i << (collides ? " (colliding)" : " (free)");
  }
  // Both kinds are well represented, so the comparison means something.
  EXPECT_GT(free_far, 50);
  EXPECT_GT(colliding_deep, 50);
}

// A robot box above an obstacle box, its bottom face parallel to the top
// face at `gap`.
Scene stacked_boxes(double gap) {
  Scene s;
  s.robot = box_mesh(V(-0.5, -0.5, 0), V(0.5, 0.5, 1));
  s.obstacles.push_back(box_mesh(V(-1, -1, -1 - gap), V(1, 1, -gap)));
  return s;
}

// Bullet's GJK on zero-margin triangles reports a contact at distance 0 for
// a gap this small against coordinates near 1: a false collision that the
// exact backend does not make and that `rrrt validate --backends bullet`
// counts as a false +. A change of this answer is a change in Bullet worth
// reading about.
TEST(BulletBackend, RegressionTinyGapCalledColliding) {
  const Pose lifted(V(0, 0, 0), Eigen::Quaterniond(Eigen::AngleAxisd(0.3, V(0, 0, 1))));
  const Scene scene = stacked_boxes(1e-15);
  const auto exact = make_cgal_backend(scene);
  const auto bullet = make_collision_backend("bullet", scene);
  EXPECT_FALSE(exact->in_collision(lifted));
  EXPECT_TRUE(bullet->in_collision(lifted));
  // A clear gap is free for both.
  const Scene apart = stacked_boxes(1e-3);
  EXPECT_FALSE(make_collision_backend("bullet", apart)->in_collision(lifted));
  EXPECT_FALSE(make_cgal_backend(apart)->in_collision(lifted));
}

TEST(BulletBackend, RefusesWhatItCannotAnswer) {
  const auto bullet = make_collision_backend("bullet", torus_scene());
  EXPECT_FALSE(bullet->capabilities().distance);
  EXPECT_FALSE(bullet->capabilities().contacts);
  EXPECT_FALSE(bullet->capabilities().clearance);
  EXPECT_FALSE(bullet->capabilities().containment);
  DistanceResult d;
  ContactResult c;
  ClearanceResult r;
  EXPECT_THROW(bullet->distance(Pose::identity(), DistanceRequest{}, d), std::logic_error);
  EXPECT_THROW(bullet->contacts(Pose::identity(), ContactRequest{}, c), std::logic_error);
  EXPECT_THROW(bullet->clearance(Pose::identity(), ClearanceRequest{}, r), std::logic_error);
}

}  // namespace

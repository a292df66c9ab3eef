// Randomized checks of the exact backend: tree traversal against brute force
// over all pairs (CGAL's naive_vs_tree style), against CGAL's stock
// Rigid_triangle_mesh_collision_detection, and FCL against it on clear cases.
#include "geometry/cgal/brute_force_collision.h"
#include "geometry/cgal/cgal_backend.h"
#include "geometry/cgal/stock_cgal_collision.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

namespace {

using namespace rrrt::geometry;
using rrrt::test::box_mesh;
using V = Eigen::Vector3d;

using Key = std::tuple<int, int, int>;

std::vector<Key> sorted_keys(const std::vector<TrianglePair>& pairs) {
  std::vector<Key> keys;
  for (const auto& p : pairs) keys.emplace_back(p.obstacle, p.obstacle_triangle, p.robot_triangle);
  std::sort(keys.begin(), keys.end());
  return keys;
}

TEST(ExactCollisionRandom, TreeMatchesBruteForceOnRandomSoups) {
  int colliding = 0, free = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    std::mt19937 rng(seed);
    Scene scene;
    scene.robot = rrrt::test::random_soup(rng, 25, 1.0);
    scene.obstacles.push_back(rrrt::test::random_soup(rng, 40, 2.0));
    scene.obstacles.push_back(rrrt::test::random_soup(rng, 15, 1.0));
    // Duplicates (same and flipped orientation, own vertex copies) are
    // grouped in the trees: every member pair must still be reported.
    for (TriangleMesh* m : {&scene.robot, &scene.obstacles[0]}) {
      const std::size_t n = m->triangles.size();
      for (std::size_t f = 0; f < n; f += 3) {
        const int base = static_cast<int>(m->vertices.size());
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d p = m->corner(f, k);
          m->vertices.push_back(p);
        }
        if (f % 2) {
          m->triangles.push_back({base, base + 2, base + 1});
        } else {
          m->triangles.push_back({base, base + 1, base + 2});
        }
      }
    }
    CgalBackend backend(scene);
    CollisionRequest all;
    all.first_hit_only = false;
    all.max_pairs = 1u << 30;
    for (int i = 0; i < 60; ++i) {
      // Half exact grid poses (contacts stay exact contacts), half generic.
      const Pose pose = i % 2 == 0 ? rrrt::test::grid_pose(rng, 12, 0.125) : rrrt::test::random_pose(rng, -1.0, 2.0);
      const std::vector<Key> want = sorted_keys(cgal::brute_force_pairs(scene, pose));
      CollisionResult r;
      backend.collide(pose, all, r);
      ASSERT_EQ(sorted_keys(r.pairs), want) << "seed " << seed << " pose " << i;
      CollisionRequest first;
      first.containment = false;
      backend.collide(pose, first, r);
      ASSERT_EQ(r.in_collision, !want.empty()) << "seed " << seed << " pose " << i;
      (want.empty() ? free : colliding)++;
    }
  }
  // The sample must exercise both answers.
  EXPECT_GT(colliding, 100);
  EXPECT_GT(free, 100);
}

// A hint of recent hits (the planners' first-hit queries) changes which
// witness is reported and how much is tested, never the verdict: along runs
// of nearby poses every answer matches brute force, every witness is a pair
// that intersects, a repeated colliding pose costs one test, and a hint
// filled on another scene is cleared rather than trusted.
TEST(ExactCollisionRandom, RecentHitsHintKeepsEveryVerdict) {
  std::mt19937 rng(7);
  Scene scene, other;
  scene.robot = rrrt::test::random_soup(rng, 25, 1.0);
  scene.obstacles.push_back(rrrt::test::random_soup(rng, 60, 2.0));
  other.robot = rrrt::test::random_soup(rng, 5, 1.0);
  other.obstacles.push_back(rrrt::test::random_soup(rng, 5, 2.0));
  CgalBackend backend(scene), other_backend(other);
  CollisionHint hint;
  CollisionRequest hinted;
  hinted.containment = false;
  hinted.hint = &hint;
  int colliding = 0, repeated_hits = 0;
  for (int run = 0; run < 30; ++run) {
    Pose pose = rrrt::test::random_pose(rng, -1.0, 2.0);
    const Eigen::Vector3d step = Eigen::Vector3d::Random() * 0.05;
    for (int i = 0; i < 10; ++i, pose.translation += step) {
      const auto want = cgal::brute_force_pairs(scene, pose);
      CollisionResult r;
      backend.collide(pose, hinted, r);
      ASSERT_EQ(r.in_collision, !want.empty()) << "run " << run << " step " << i;
      if (!r.in_collision) continue;
      ++colliding;
      ASSERT_EQ(r.pairs.size(), 1u);
      const Key got{r.pairs[0].obstacle, r.pairs[0].obstacle_triangle, r.pairs[0].robot_triangle};
      const std::vector<Key> keys = sorted_keys(want);
      EXPECT_TRUE(std::binary_search(keys.begin(), keys.end(), got)) << "run " << run << " step " << i;
      CollisionResult again;
      backend.collide(pose, hinted, again);
      EXPECT_TRUE(again.in_collision);
      repeated_hits += again.tests == 1 ? 1 : 0;
    }
    if (run % 10 == 9) {
      // Another scene's query through the same hint, then this scene again.
      const void* filled_on = hint.scene;
      const Pose elsewhere = rrrt::test::random_pose(rng, -1.0, 2.0);
      CollisionResult r;
      other_backend.collide(elsewhere, hinted, r);
      EXPECT_EQ(r.in_collision, !cgal::brute_force_pairs(other, elsewhere).empty());
      EXPECT_NE(hint.scene, filled_on);
      EXPECT_EQ(hint.count, r.in_collision ? 1u : 0u);  // cleared, then this query's hit
    }
  }
  EXPECT_GT(colliding, 50);
  EXPECT_EQ(repeated_hits, colliding);
}

TEST(ExactCollisionRandom, TouchingGridContactsMatchBruteForce) {
  // Unit cubes on a unit grid: at integer offsets every contact is exact
  // touching (faces, edges, vertices), the hardest case for culling.
  Scene scene;
  scene.robot = box_mesh(V(0, 0, 0), V(1, 1, 1));
  for (int k = 0; k < 3; ++k) scene.obstacles.push_back(box_mesh(V(2 * k, 0, 0), V(2 * k + 1, 1, 1)));
  CgalBackend backend(scene);
  int touching = 0;
  for (int x = -2; x <= 6; ++x)
    for (int y = -2; y <= 2; ++y)
      for (int z = -2; z <= 2; ++z) {
        const Pose pose(V(x, y, z), Eigen::Quaterniond::Identity());
        const bool want = !cgal::brute_force_pairs(scene, pose).empty();
        CollisionRequest req;
        req.containment = false;
        CollisionResult r;
        backend.collide(pose, req, r);
        ASSERT_EQ(r.in_collision, want) << x << " " << y << " " << z;
        touching += want;
      }
  EXPECT_GT(touching, 20);
}

Scene closed_scene() {
  Scene scene;
  scene.robot = rrrt::test::torus_mesh(0.6, 0.15, 20, 10);
  scene.obstacles.push_back(rrrt::test::torus_mesh(1.0, 0.3, 32, 12));
  scene.obstacles.push_back(box_mesh(V(1.5, -0.5, -0.5), V(2.5, 0.5, 0.5)));
  // A big closed shell the robot can sit inside of.
  scene.obstacles.push_back(box_mesh(V(-0.5, 2.0, -1.5), V(2.5, 5.0, 1.5)));
  return scene;
}

TEST(ExactCollisionRandom, MatchesStockCgalRigidCollisionDetection) {
  const Scene scene = closed_scene();
  CgalBackend backend(scene);
  cgal::StockCgalCollision stock(scene);
  std::mt19937 rng(99);
  int colliding = 0, contained = 0;
  for (int i = 0; i < 300; ++i) {
    const Pose pose = rrrt::test::random_pose(rng, -1.5, 3.5);
    CollisionResult r;
    backend.collide(pose, CollisionRequest{}, r);
    ASSERT_EQ(r.in_collision, stock.collides(pose)) << "pose " << i;
    colliding += r.in_collision;
    contained += r.by_containment;
  }
  EXPECT_GT(colliding, 30);
  EXPECT_GT(contained, 3);
  EXPECT_LT(colliding, 270);
}

TEST(ExactCollisionRandom, FclAgreesAwayFromContact) {
  const Scene scene = closed_scene();
  CgalBackend exact(scene);
  const auto fcl = make_collision_backend("fcl", scene);
  std::mt19937 rng(5);
  int compared = 0, disagreements_near_contact = 0;
  for (int i = 0; i < 500; ++i) {
    const Pose pose = rrrt::test::random_pose(rng, -1.5, 3.5);
    CollisionResult e, f;
    exact.collide(pose, CollisionRequest{}, e);
    fcl->collide(pose, CollisionRequest{}, f);
    if (e.by_containment) {
      EXPECT_FALSE(f.in_collision) << "FCL is documented to miss containment";
      continue;
    }
    DistanceResult d;
    fcl->distance(pose, DistanceRequest{}, d);
    ++compared;
    if (e.in_collision != f.in_collision) {
      // Only allowed where FCL itself sees (near) contact.
      EXPECT_LT(d.distance, 1e-6) << "pose " << i;
      ++disagreements_near_contact;
    }
    if (d.distance > 1e-6) {
      EXPECT_FALSE(e.in_collision) << "pose " << i;
    }
  }
  EXPECT_GT(compared, 400);
  EXPECT_LE(disagreements_near_contact, 2);
}

TEST(ExactCollisionRandom, FclDistanceWitnessesAreWorldPoints) {
  Scene scene;
  scene.robot = box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  scene.obstacles.push_back(rrrt::test::unit_box());
  const auto fcl = make_collision_backend("fcl", scene);
  DistanceResult d;
  fcl->distance(Pose(V(0.5, 0.5, 2.0), Eigen::Quaterniond::Identity()), DistanceRequest{}, d);
  EXPECT_NEAR(d.distance, 0.5, 1e-9);
  EXPECT_NEAR(d.robot_point.z(), 1.5, 1e-9);
  EXPECT_NEAR(d.obstacle_point.z(), 1.0, 1e-9);
  EXPECT_EQ(d.guarantee, Guarantee::Approximate);
  EXPECT_EQ(d.pair.obstacle, 0);
  fcl->distance(Pose(V(0.9, 0.5, 0.5), Eigen::Quaterniond::Identity()), DistanceRequest{}, d);
  EXPECT_EQ(d.distance, 0.0);
  EXPECT_EQ(fcl->counters().distance_queries.load(), 2u);
}

}  // namespace

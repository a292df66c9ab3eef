// One collision backend queried from several threads at once (the backends'
// documented promise: const queries are thread safe). Each thread answers
// the same poses in a different order; every answer must equal the one a
// single thread computed first. Under ThreadSanitizer (.ci/sanitize.sh,
// build-tsan) the same test also proves the queries free of data races.
#include "support/test_meshes.h"

#include "geometry/collision_backend.h"
#include "geometry/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <random>
#include <thread>

namespace {

using rrrt::geometry::CollisionBackend;

constexpr int kThreads = 4;
constexpr int kPoses = 150;

struct Answer {
  bool collides = false;
  int robot_triangle = -1;
  double distance = 0;
  std::size_t contacts = 0;
  bool operator==(const Answer& o) const {
    return collides == o.collides && robot_triangle == o.robot_triangle && distance == o.distance &&
           contacts == o.contacts;
  }
};

// A torus robot in a scene of a box, a torus and a random soup (touching,
// coplanar and degenerate triangles), near enough that a third of the poses
// collide.
rrrt::geometry::Scene test_scene() {
  std::mt19937 rng(9);
  rrrt::geometry::Scene scene;
  scene.robot = rrrt::test::torus_mesh(0.6, 0.2, 12, 8);
  scene.obstacles.push_back(rrrt::test::box_mesh(Eigen::Vector3d(-2, -2, -2), Eigen::Vector3d(-1, 2, 2)));
  scene.obstacles.push_back(rrrt::test::torus_mesh(1.0, 0.25, 16, 8, Eigen::Vector3d(1, 0, 0)));
  scene.obstacles.push_back(rrrt::test::random_soup(rng, 60, 2.0));
  return scene;
}

Answer query(const CollisionBackend& backend, const rrrt::geometry::Pose& pose) {
  Answer a;
  rrrt::geometry::CollisionRequest request;
  request.first_hit_only = false;
  request.max_pairs = 4;
  rrrt::geometry::CollisionResult hit;
  backend.collide(pose, request, hit);
  a.collides = hit.in_collision;
  if (!hit.pairs.empty()) a.robot_triangle = hit.pairs[0].robot_triangle;
  const auto caps = backend.capabilities();
  if (caps.distance) {
    rrrt::geometry::DistanceResult d;
    backend.distance(pose, {}, d);
    a.distance = d.distance;
  }
  if (caps.contacts) {
    rrrt::geometry::ContactResult c;
    rrrt::geometry::ContactRequest request_c;
    request_c.eps = 0.05;
    backend.contacts(pose, request_c, c);
    a.contacts = c.pairs.size();
  }
  return a;
}

void expect_thread_safe(const std::string& name) {
  const auto backend = rrrt::geometry::make_collision_backend(name, test_scene());
  std::mt19937 rng(1);
  std::vector<rrrt::geometry::Pose> poses;
  for (int i = 0; i < kPoses; ++i) poses.push_back(rrrt::test::random_pose(rng, -1.5, 2.5));
  std::vector<Answer> expected;
  backend->reset_counters();
  for (const auto& p : poses) expected.push_back(query(*backend, p));
  const std::uint64_t single = backend->counters().collision_queries.load();
  const auto colliding = std::count_if(expected.begin(), expected.end(), [](const Answer& a) { return a.collides; });
  ASSERT_GT(colliding, kPoses / 10) << "the scene should make collisions common";
  ASSERT_LT(colliding, kPoses) << "and free poses too";

  backend->reset_counters();
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      std::vector<int> order(kPoses);
      for (int i = 0; i < kPoses; ++i) order[i] = i;
      std::shuffle(order.begin(), order.end(), std::mt19937(100 + t));
      for (int i : order)
        if (!(query(*backend, poses[i]) == expected[i])) ++mismatches;
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(mismatches.load(), 0) << name << ": answers from concurrent threads differ from single-threaded ones";
  // The counters are shared atomics: every query of every thread is counted.
  EXPECT_EQ(backend->counters().collision_queries.load(), kThreads * single) << name;
}

TEST(ConcurrentQueries, ExactBackendFromFourThreads) { expect_thread_safe("cgal"); }

#if RRRT_WITH_FCL
TEST(ConcurrentQueries, FclBackendFromFourThreads) { expect_thread_safe("fcl"); }
#endif

#if RRRT_WITH_BULLET
TEST(ConcurrentQueries, BulletBackendFromFourThreads) { expect_thread_safe("bullet"); }
#endif

}  // namespace

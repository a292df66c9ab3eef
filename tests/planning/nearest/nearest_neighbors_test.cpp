#include "planning/nearest/nearest_neighbors.h"
#include "planning/nearest/brute_force_nearest.h"
#include "planning/nearest/disp_kd_tree.h"
#include "planning/space/random.h"

#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace rrrt::planning;
using rrrt::geometry::DispMetric;
using rrrt::geometry::Pose;
using V = Eigen::Vector3d;

std::shared_ptr<const DispMetric> elongated_robot(Rng& rng) {
  std::vector<V> pts;
  for (int i = 0; i < 200; ++i) pts.emplace_back(3 * rng.normal(), 0.7 * rng.normal(), 0.3 * rng.normal());
  return std::make_shared<const DispMetric>(DispMetric::from_points(pts));
}

Pose random_pose(Rng& rng, double spread) {
  return Pose(V(rng.uniform(-spread, spread), rng.uniform(-spread, spread), rng.uniform(-spread, spread)),
              rng.uniform_rotation());
}

void expect_same(const NearestNeighbors& a, const NearestNeighbors& b, const Pose& q, Rng& rng) {
  EXPECT_EQ(a.nearest(q), b.nearest(q));
  for (std::size_t k : {1u, 7u, 40u}) {
    const auto ka = a.k_nearest(q, k), kb = b.k_nearest(q, k);
    ASSERT_EQ(ka.size(), kb.size());
    for (std::size_t i = 0; i < ka.size(); ++i) EXPECT_EQ(ka[i], kb[i]) << "k=" << k << " i=" << i;
  }
  // A radius that catches a few dozen poses, and one exactly at a distance.
  const auto k20 = b.k_nearest(q, 20);
  const double r = k20.empty() ? 1.0 : k20.back().distance * rng.uniform(0.5, 1.5);
  EXPECT_EQ(a.within_radius(q, r), b.within_radius(q, r));
  if (!k20.empty()) {
    EXPECT_EQ(a.within_radius(q, k20.back().distance), b.within_radius(q, k20.back().distance));
  }
}

TEST(NearestNeighbors, KdTreeEqualsBruteForceOnTenThousandPoses) {
  Rng rng(2024);
  const auto metric = elongated_robot(rng);
  DispKdTree tree(metric);
  BruteForceNearest brute(metric);
  const std::vector<std::size_t> checkpoints = {1, 2, 31, 32, 33, 64, 65, 500, 2000, 10000};
  std::size_t next = 0;
  while (brute.size() < 10000) {
    Pose q = random_pose(rng, 20);
    if (brute.size() % 97 == 5) q = brute.pose(rng.uniform_int(brute.size()));  // exact duplicates: ties by id
    tree.add(q);
    brute.add(q);
    if (next < checkpoints.size() && brute.size() == checkpoints[next]) {
      ++next;
      const int queries = brute.size() == 10000 ? 150 : 20;
      for (int i = 0; i < queries; ++i) {
        Pose query = random_pose(rng, 25);
        if (i % 5 == 0) query = brute.pose(rng.uniform_int(brute.size()));  // distance 0 (and duplicates)
        if (i % 5 == 1) {                                                   // a tiny move from a stored pose
          query = brute.pose(rng.uniform_int(brute.size()));
          query.translation += V(1e-9, 0, 0);
        }
        expect_same(tree, brute, query, rng);
      }
    }
  }
  EXPECT_EQ(tree.size(), 10000u);
  // Sublinear: far fewer exact DISP evaluations than brute force.
  tree.reset_counters();
  brute.reset_counters();
  for (int i = 0; i < 100; ++i) {
    const Pose q = random_pose(rng, 20);
    tree.nearest(q);
    brute.nearest(q);
  }
  EXPECT_LT(tree.counters().exact_distances, 100u * 10000u / 20u);
  // The counted effort a planner's work is charged (search_work): the
  // kd-tree's node bounds and cheap embedded bounds, brute force's exact
  // evaluations only.
  EXPECT_GT(tree.counters().box_bounds, 100u);
  EXPECT_GT(tree.counters().embedded_distances, tree.counters().exact_distances);
  EXPECT_EQ(brute.counters().exact_distances, 100u * 10000u);
  EXPECT_EQ(brute.counters().box_bounds + brute.counters().embedded_distances, 0u);
}

TEST(NearestNeighbors, FrontierInsertionOrderStaysExact) {
  // A planner's tree grows outward: insert sorted along x.
  Rng rng(7);
  const auto metric = elongated_robot(rng);
  std::vector<Pose> poses;
  for (int i = 0; i < 3000; ++i) poses.push_back(random_pose(rng, 30));
  std::sort(poses.begin(), poses.end(),
            [](const Pose& a, const Pose& b) { return a.translation.x() < b.translation.x(); });
  DispKdTree tree(metric);
  BruteForceNearest brute(metric);
  for (const auto& p : poses) {
    tree.add(p);
    brute.add(p);
  }
  for (int i = 0; i < 50; ++i) expect_same(tree, brute, random_pose(rng, 35), rng);
}

TEST(NearestNeighbors, FlatRobotAndLargeCoordinates) {
  Rng rng(3);
  const auto metric =
      std::make_shared<const DispMetric>(DispMetric::from_points({V(0, 0, 0), V(2, 0, 0), V(2, 1, 0), V(0, 1, 0)}));
  DispKdTree tree(metric);
  BruteForceNearest brute(metric);
  for (int i = 0; i < 2000; ++i) {
    Pose p = random_pose(rng, 1);
    p.translation += V(1e6, -2e6, 5e5);
    tree.add(p);
    brute.add(p);
  }
  for (int i = 0; i < 50; ++i) {
    Pose q = random_pose(rng, 1);
    q.translation += V(1e6, -2e6, 5e5);
    expect_same(tree, brute, q, rng);
  }
}

TEST(NearestNeighbors, EmptyAndClear) {
  Rng rng(1);
  const auto metric = elongated_robot(rng);
  for (const std::string& name : nearest_neighbor_names()) {
    auto nn = make_nearest_neighbors(name, metric);
    EXPECT_EQ(nn->name(), name);
    EXPECT_THROW(nn->nearest(Pose()), std::logic_error);
    EXPECT_TRUE(nn->k_nearest(Pose(), 3).empty());
    EXPECT_TRUE(nn->within_radius(Pose(), 10).empty());
    for (int i = 0; i < 100; ++i) nn->add(random_pose(rng, 1));
    EXPECT_EQ(nn->size(), 100u);
    EXPECT_EQ(nn->k_nearest(Pose(), 1000).size(), 100u);
    nn->clear();
    EXPECT_EQ(nn->size(), 0u);
    nn->add(Pose());
    EXPECT_EQ(nn->nearest(Pose()).id, 0u);
    EXPECT_EQ(nn->nearest(Pose()).distance, 0.0);
  }
  EXPECT_THROW(make_nearest_neighbors("octree", metric), rrrt::InputError);
}

}  // namespace

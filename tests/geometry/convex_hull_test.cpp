#include "geometry/convex_hull.h"

#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace {

using rrrt::geometry::convex_hull_vertices;
using V = Eigen::Vector3d;

bool contains(const std::vector<V>& set, const V& p) { return std::find(set.begin(), set.end(), p) != set.end(); }

double support(const std::vector<V>& pts, const V& dir) {
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& p : pts) best = std::max(best, p.dot(dir));
  return best;
}

std::vector<V> cube_corners(double h) {
  std::vector<V> c;
  for (int i = 0; i < 8; ++i) c.emplace_back((i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h);
  return c;
}

TEST(ConvexHull, EmptyInputGivesEmptyHull) { EXPECT_TRUE(convex_hull_vertices({}).empty()); }

TEST(ConvexHull, RepeatedPointGivesThatPoint) {
  const auto h = convex_hull_vertices({V(1, 2, 3), V(1, 2, 3), V(1, 2, 3)});
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0], V(1, 2, 3));
}

TEST(ConvexHull, CollinearKeepsBothEndsEvenWhenFirstPointIsInside) {
  // CGAL 5.5's convex_hull_3 measures from the first point: it would lose -1.
  const auto h = convex_hull_vertices({V(0, 0, 0), V(-1, -1, -1), V(2, 2, 2), V(1, 1, 1), V(0.5, 0.5, 0.5)});
  ASSERT_EQ(h.size(), 2u);
  EXPECT_TRUE(contains(h, V(-1, -1, -1)));
  EXPECT_TRUE(contains(h, V(2, 2, 2)));
}

TEST(ConvexHull, TwoPoints) {
  const auto h = convex_hull_vertices({V(0, 0, 1), V(0, 0, 0)});
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0], V(0, 0, 0));  // sorted lexicographically
}

TEST(ConvexHull, CoplanarSquareDropsEdgeAndInteriorPoints) {
  std::vector<V> pts = {V(0, 0, 5), V(2, 0, 5), V(2, 2, 5), V(0, 2, 5),       // corners
                        V(1, 0, 5), V(2, 1, 5), V(1, 1, 5), V(0.5, 1.5, 5)};  // edge midpoints, interior
  const auto h = convex_hull_vertices(pts);
  ASSERT_EQ(h.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(contains(h, pts[static_cast<std::size_t>(i)]));
}

TEST(ConvexHull, TiltedCoplanarPolygons) {
  // Exactly coplanar (representable) points in tilted planes.
  const auto tri =
      convex_hull_vertices({V(3, 0, 0), V(0, 3, 0), V(0, 0, 3), V(1.5, 1.5, 0), V(1, 1, 1), V(0.5, 0.5, 2)});
  ASSERT_EQ(tri.size(), 3u);
  EXPECT_TRUE(contains(tri, V(3, 0, 0)));
  EXPECT_TRUE(contains(tri, V(0, 3, 0)));
  EXPECT_TRUE(contains(tri, V(0, 0, 3)));
  const auto sq =
      convex_hull_vertices({V(0.5, 0.5, 0.5), V(0, 0, 0), V(1, 0, 1), V(1, 1, 1), V(0, 1, 0), V(0.5, 0, 0.5)});
  ASSERT_EQ(sq.size(), 4u);
  EXPECT_FALSE(contains(sq, V(0.5, 0, 0.5)));
}

TEST(ConvexHull, CubeWithInteriorPointsGivesItsCorners) {
  std::vector<V> pts = cube_corners(1.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.99, 0.99);
  for (int i = 0; i < 500; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  std::shuffle(pts.begin(), pts.end(), rng);
  const auto h = convex_hull_vertices(pts);
  ASSERT_EQ(h.size(), 8u);
  for (const auto& c : cube_corners(1.0)) EXPECT_TRUE(contains(h, c));
}

TEST(ConvexHull, SupportFunctionEqualsInputsOnRandomClouds) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<V> pts;
    for (int i = 0; i < 300; ++i) pts.emplace_back(g(rng), 2 * g(rng), 0.5 * g(rng));
    const auto h = convex_hull_vertices(pts);
    EXPECT_LT(h.size(), pts.size());
    for (const auto& p : h) EXPECT_TRUE(contains(pts, p));  // a subset, bit for bit
    for (int d = 0; d < 200; ++d) {
      const V dir(g(rng), g(rng), g(rng));
      EXPECT_EQ(support(h, dir), support(pts, dir));
    }
  }
}

TEST(ConvexHull, OrderDoesNotMatter) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  std::vector<V> pts;
  for (int i = 0; i < 100; ++i) pts.emplace_back(g(rng), g(rng), g(rng));
  const auto a = convex_hull_vertices(pts);
  std::reverse(pts.begin(), pts.end());
  EXPECT_EQ(a, convex_hull_vertices(pts));
}

TEST(ConvexHull, NonFiniteThrows) {
  EXPECT_THROW(convex_hull_vertices({V(0, 0, 0), V(std::nan(""), 0, 0)}), rrrt::InputError);
  EXPECT_THROW(convex_hull_vertices({V(std::numeric_limits<double>::infinity(), 0, 0)}), rrrt::InputError);
}

}  // namespace

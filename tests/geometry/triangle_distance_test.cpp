#include "geometry/triangle_distance.h"
#include "geometry/exact_reference.h"

#include <gtest/gtest.h>

#include <random>

namespace {

using rrrt::geometry::closest_points_disjoint_triangles;
using rrrt::geometry::exact_triangle_squared_distance;
using rrrt::geometry::TriangleCorners;
using V = Eigen::Vector3d;

TriangleCorners random_triangle(std::mt19937_64& rng, int degeneracy) {
  std::uniform_real_distribution<double> u(-1, 1);
  TriangleCorners t{V(u(rng), u(rng), u(rng)), V(u(rng), u(rng), u(rng)), V(u(rng), u(rng), u(rng))};
  switch (degeneracy) {
    case 1: t[2] = t[1]; break;                       // two equal corners: a segment
    case 2: t[1] = t[2] = t[0]; break;                // a point
    case 3: t[2] = 0.25 * t[0] + 0.75 * t[1]; break;  // (nearly) collinear
    case 4: t[2] = t[1] + V(1e-13, 0, 0); break;      // needle
    default: break;
  }
  return t;
}

TEST(TriangleDistance, MatchesExactOnRandomPairs) {
  std::mt19937_64 rng(7);
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const TriangleCorners a = random_triangle(rng, i % 5);
    TriangleCorners b = random_triangle(rng, (i / 5) % 5);
    for (auto& v : b) v += V(0.8, 0, 0);
    const double exact = exact_triangle_squared_distance(a[0], a[1], a[2], b[0], b[1], b[2]);
    if (exact == 0) continue;  // intersecting: the disjoint formula does not apply
    const auto c = closest_points_disjoint_triangles(a, b);
    EXPECT_NEAR(c.squared_distance, exact, 1e-12 + 1e-9 * exact) << i;
    EXPECT_NEAR((c.p - c.q).squaredNorm(), c.squared_distance, 1e-15);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(TriangleDistance, HandBuilt) {
  const TriangleCorners floor{V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)};
  // A vertex above the interior.
  const TriangleCorners above{V(0.25, 0.25, 0.5), V(0.25, 0.25, 2), V(1, 1, 2)};
  auto c = closest_points_disjoint_triangles(above, floor);
  EXPECT_DOUBLE_EQ(c.squared_distance, 0.25);
  EXPECT_EQ(c.p, V(0.25, 0.25, 0.5));
  EXPECT_TRUE(c.q.isApprox(V(0.25, 0.25, 0)));
  // Crossed edges 0.5 apart.
  const TriangleCorners cross{V(0.5, -1, -0.5), V(0.5, 1, -0.5), V(0.5, 0, -2)};
  c = closest_points_disjoint_triangles(cross, floor);
  EXPECT_NEAR(c.squared_distance, 0.25, 1e-15);
  // A point triangle.
  const TriangleCorners point{V(2, 0, 0), V(2, 0, 0), V(2, 0, 0)};
  c = closest_points_disjoint_triangles(point, floor);
  EXPECT_DOUBLE_EQ(c.squared_distance, 1.0);
}

}  // namespace

// Feature edges, colour map and downsampling: the renderer's non-GL parts.
#include "render/feature_edges.h"
#include "render/color.h"
#include "render/distinct_triangles.h"
#include "render/downsample.h"
#include "render/render_meshes.h"

#include <gtest/gtest.h>

namespace rrrt::render {
namespace {

using Eigen::Vector3d;

TEST(FeatureEdges, BoxHasItsTwelveEdgesNotTheFaceDiagonals) {
  EXPECT_EQ(feature_edges(test::box(Vector3d(0, 0, 0), Vector3d(1, 2, 3)), 35.0).size(), 24u);
}

TEST(FeatureEdges, InconsistentOrientationMakesNoFalseCreases) {
  EXPECT_EQ(feature_edges(test::box(Vector3d(0, 0, 0), Vector3d(1, 1, 1), true), 35.0).size(), 24u);
}

TEST(FeatureEdges, DuplicatedCornersAreWelded) {
  // The box as a soup with three private corners per triangle.
  const auto box = test::box(Vector3d(0, 0, 0), Vector3d(1, 1, 1));
  geometry::TriangleMesh soup;
  for (const auto& t : box.triangles) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int k : t) soup.vertices.push_back(box.vertices[static_cast<std::size_t>(k)]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  EXPECT_EQ(feature_edges(soup, 35.0).size(), 24u);
}

TEST(FeatureEdges, DoubleSidedSoupCountsEachFaceOnce) {
  // Every face twice, the copy reversed (as the OMPL.app environments are).
  auto box = test::box(Vector3d(0, 0, 0), Vector3d(1, 1, 1));
  const auto n = box.triangles.size();
  for (std::size_t i = 0; i < n; ++i)
    box.triangles.push_back({box.triangles[i][0], box.triangles[i][2], box.triangles[i][1]});
  EXPECT_EQ(feature_edges(box, 35.0).size(), 24u);
  const auto kept = distinct_triangles(box, weld_vertices(box));
  ASSERT_EQ(kept.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(kept[i], i);
}

TEST(DistinctTriangles, WeldsByExactCoordinatesOnly) {
  geometry::TriangleMesh m;
  m.vertices = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(-0.0, 0, 0), Vector3d(1e-300, 0, 0)};
  m.triangles = {{0, 1, 2}, {3, 2, 1}, {4, 1, 2}, {0, 1, 7}};
  const auto weld = weld_vertices(m);
  EXPECT_EQ(weld[3], 0);  // -0.0 == 0.0
  EXPECT_EQ(weld[4], 4);  // a different point, however close
  const auto kept = distinct_triangles(m, weld);
  ASSERT_EQ(kept.size(), 2u);  // the repeat and the out-of-range triangle go
  EXPECT_EQ(kept[0], 0u);
  EXPECT_EQ(kept[1], 2u);
}

TEST(FeatureEdges, TriangleBoundaryAndDegenerateFaces) {
  auto tri = test::triangle(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0));
  EXPECT_EQ(feature_edges(tri, 35.0).size(), 6u);
  tri.vertices.push_back(Vector3d(2, 0, 0));
  tri.triangles.push_back({0, 1, 3});   // collinear: zero area, left out
  tri.triangles.push_back({0, 0, 1});   // repeated corner
  tri.triangles.push_back({0, 1, 99});  // out of range
  EXPECT_EQ(feature_edges(tri, 35.0).size(), 6u);
}

TEST(FeatureEdges, CreaseAngleThreshold) {
  // Two triangles folded by 30 degrees along the x axis.
  geometry::TriangleMesh m;
  m.vertices = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0.5, 1, 0),
                Vector3d(0.5, -std::cos(0.5236), std::sin(0.5236))};
  m.triangles = {{0, 1, 2}, {1, 0, 3}};
  EXPECT_EQ(feature_edges(m, 20.0).size(), 10u);  // 4 boundary + the fold
  EXPECT_EQ(feature_edges(m, 40.0).size(), 8u);
}

TEST(Viridis, EndsAndClamping) {
  EXPECT_NEAR(viridis(0).r, 0.267f, 1e-6);
  EXPECT_NEAR(viridis(1).g, 0.906f, 1e-6);
  EXPECT_NEAR(viridis(-3).b, viridis(0).b, 1e-6);
  EXPECT_NEAR(viridis(7).b, viridis(1).b, 1e-6);
  EXPECT_NEAR(viridis(0.0625).g, 0.5f * (0.005f + 0.176f), 1e-6);
}

TEST(Downsample, AveragesInLinearLight) {
  // 2x2 block: two black, two white opaque samples -> 50% linear = sRGB 188.
  const std::uint8_t src[16] = {0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 255};
  std::uint8_t dst[4] = {};
  downsample_box(src, 8, 2, 1, 1, dst, 4);
  EXPECT_EQ(dst[0], 188);
  EXPECT_EQ(dst[3], 255);
}

TEST(Downsample, TransparentSamplesOnlyLowerAlpha) {
  // One opaque red sample among three empty ones: red at 25% alpha, not darkened.
  const std::uint8_t src[16] = {200, 0, 0, 255, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  std::uint8_t dst[4] = {};
  downsample_box(src, 8, 2, 1, 1, dst, 4);
  EXPECT_EQ(dst[0], 200);
  EXPECT_EQ(dst[1], 0);
  EXPECT_EQ(dst[3], 64);
}

}  // namespace
}  // namespace rrrt::render

// Components and closedness of soups (geometry/cgal/soup_topology.h is CGAL-free).
#include "geometry/cgal/soup_topology.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

namespace {

using namespace rrrt::geometry;
using rrrt::geometry::cgal::analyze_soup;
using rrrt::test::box_mesh;
using rrrt::test::unit_box;
using V = Eigen::Vector3d;

TEST(SoupTopology, ClosedBoxIsOneClosedComponent) {
  const auto t = analyze_soup(unit_box());
  ASSERT_EQ(t.num_components(), 1u);
  EXPECT_TRUE(t.closed[0]);
  EXPECT_TRUE(t.any_closed());
  EXPECT_EQ(t.component, std::vector<std::int32_t>(12, 0));
}

TEST(SoupTopology, OpenOrInconsistentBoxIsNotClosed) {
  TriangleMesh open = unit_box();
  open.triangles.pop_back();
  EXPECT_FALSE(analyze_soup(open).closed[0]);
  TriangleMesh flipped = unit_box();
  std::swap(flipped.triangles[4][0], flipped.triangles[4][1]);
  EXPECT_FALSE(analyze_soup(flipped).closed[0]);
  EXPECT_TRUE(analyze_soup(box_mesh(V(0, 0, 0), V(1, 1, 1), true)).closed[0]);  // inward is consistent too
  TriangleMesh fin = unit_box();  // an extra triangle on an edge: three faces there
  fin.vertices.push_back(V(0.5, -1, 0.5));
  fin.triangles.push_back({0, 1, 8});
  EXPECT_FALSE(analyze_soup(fin).closed[0]);
}

TEST(SoupTopology, DuplicateFacesCountOnce) {
  // Every triangle twice with opposite orientations (OMPL.app's double-sided
  // meshes): closed, each face weighted once, outward.
  TriangleMesh two_sided = unit_box();
  const std::size_t n = two_sided.triangles.size();
  for (std::size_t f = 0; f < n; ++f) {
    auto t = two_sided.triangles[f];
    std::swap(t[1], t[2]);
    two_sided.triangles.push_back(t);
  }
  auto t = analyze_soup(two_sided);
  ASSERT_EQ(t.num_components(), 1u);
  EXPECT_TRUE(t.closed[0]);
  int weighted = 0;
  for (std::size_t f = 0; f < t.winding_weight.size(); ++f) {
    if (t.winding_weight[f] == 0) continue;
    ++weighted;
    // Outward: the weight is +1 for the original (outward) copy, -1 for the flipped one.
    EXPECT_EQ(t.winding_weight[f], f < n ? 1 : -1) << f;
  }
  EXPECT_EQ(weighted, 12);
  // The same face twice in one orientation is one face too.
  TriangleMesh doubled = unit_box();
  doubled.triangles.push_back(doubled.triangles[0]);
  EXPECT_TRUE(analyze_soup(doubled).closed[0]);
  // One face double-sided, the others single-sided and inward: inward wins.
  TriangleMesh mixed = box_mesh(V(0, 0, 0), V(1, 1, 1), true);
  auto flipped = mixed.triangles[3];
  std::swap(flipped[0], flipped[1]);
  mixed.triangles.push_back(flipped);
  t = analyze_soup(mixed);
  EXPECT_TRUE(t.closed[0]);
  for (std::size_t f = 0; f < 12; ++f) EXPECT_EQ(t.winding_weight[f], 1) << f;
  EXPECT_EQ(t.winding_weight[12], 0);
}

TEST(SoupTopology, VerticesAreIdentifiedByCoordinates) {
  TriangleMesh soup;
  const TriangleMesh box = unit_box();
  for (std::size_t f = 0; f < box.triangles.size(); ++f) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(box.corner(f, k));
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  const auto t = analyze_soup(soup);
  ASSERT_EQ(t.num_components(), 1u);
  EXPECT_TRUE(t.closed[0]);
}

TEST(SoupTopology, ComponentsAndDegenerateTriangles) {
  TriangleMesh two = unit_box();
  append_mesh(two, box_mesh(V(5, 5, 5), V(6, 6, 6)));
  TriangleMesh open_part = unit_box();
  open_part.triangles.pop_back();
  for (auto& p : open_part.vertices) p += V(10, 0, 0);
  append_mesh(two, open_part);
  // A repeated-vertex triangle on an edge of the first box: ignored for closedness.
  two.triangles.push_back({0, 0, 1});
  const auto t = analyze_soup(two);
  ASSERT_EQ(t.num_components(), 3u);
  EXPECT_TRUE(t.closed[0]);
  EXPECT_TRUE(t.closed[1]);
  EXPECT_FALSE(t.closed[2]);
  EXPECT_EQ(t.component.back(), 0);
  EXPECT_EQ(t.component[12], 1);
  EXPECT_EQ(t.component[24], 2);
}

}  // namespace

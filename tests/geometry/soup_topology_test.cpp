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
  TriangleMesh doubled = unit_box();  // a face used twice: an edge with four triangles
  doubled.triangles.push_back(doubled.triangles[0]);
  EXPECT_FALSE(analyze_soup(doubled).closed[0]);
  EXPECT_TRUE(analyze_soup(box_mesh(V(0, 0, 0), V(1, 1, 1), true)).closed[0]);  // inward is consistent too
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

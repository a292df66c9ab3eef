#include "datasets/degenerate_suite.h"
#include "geometry/collision_backend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace {

using rrrt::datasets::degenerate_suite;

TEST(DegenerateSuite, NamesAreUniqueAndStable) {
  const auto names = rrrt::datasets::degenerate_suite_names();
  EXPECT_GE(names.size(), 40u);
  std::set<std::string> unique(names.begin(), names.end());
  EXPECT_EQ(unique.size(), names.size());
}

TEST(DegenerateSuite, CoversEveryCategory) {
  std::set<std::string> categories;
  for (const auto& c : degenerate_suite()) categories.insert(c.category);
  for (const char* want : {"zero-area", "needle", "duplicate", "flipped", "t-junction", "non-manifold", "coplanar",
                           "vertex-face", "edge-edge", "tiny-gap", "offset-1e6", "rotated", "containment"})
    EXPECT_TRUE(categories.count(want)) << want;
}

// The exact reference reproduces what each case was designed to be: this
// checks the reference and the generator against each other.
TEST(DegenerateSuite, GroundTruthMatchesDesign) {
  int collisions = 0, free = 0;
  for (const auto& c : degenerate_suite()) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(c.truth.in_collision, c.designed_collision);
    (c.truth.in_collision ? collisions : free)++;
    if (c.truth.in_collision) {
      EXPECT_EQ(c.truth.squared_distance, 0.0);
    } else {
      EXPECT_GT(c.truth.squared_distance, 0.0);
    }
    if (c.designed_squared_distance) {
      EXPECT_NEAR(c.truth.squared_distance, *c.designed_squared_distance, 1e-9 * *c.designed_squared_distance);
    }
    if (c.category == "containment" && c.truth.in_collision) {
      EXPECT_TRUE(c.truth.by_containment);
    }
  }
  // Both answers are well represented.
  EXPECT_GE(collisions, 15);
  EXPECT_GE(free, 15);
}

TEST(DegenerateSuite, Deterministic) {
  const auto a = degenerate_suite(), b = degenerate_suite();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].truth.in_collision, b[i].truth.in_collision);
    EXPECT_EQ(a[i].truth.squared_distance, b[i].truth.squared_distance);
    EXPECT_EQ(a[i].scene.robot.vertices, b[i].scene.robot.vertices);
  }
}

}  // namespace

namespace {

// The exact backend's collision answer equals the ground truth in every case,
// its distance is 0 exactly for the colliding cases and matches the exact
// distance elsewhere, and its contact query never yields NaN.
TEST(DegenerateSuite, ExactBackendMatchesGroundTruth) {
  for (const auto& c : degenerate_suite()) {
    SCOPED_TRACE(c.name);
    const auto backend = rrrt::geometry::make_collision_backend("cgal", c.scene);
    rrrt::geometry::CollisionResult cr;
    backend->collide(c.pose, rrrt::geometry::CollisionRequest{}, cr);
    EXPECT_EQ(cr.status, rrrt::geometry::QueryStatus::Decided);
    EXPECT_EQ(cr.in_collision, c.truth.in_collision);
    EXPECT_EQ(cr.by_containment, c.truth.by_containment);

    rrrt::geometry::DistanceResult dr;
    backend->distance(c.pose, rrrt::geometry::DistanceRequest{}, dr);
    EXPECT_EQ(dr.distance == 0, c.truth.in_collision);
    const double d = std::sqrt(c.truth.squared_distance);
    EXPECT_NEAR(dr.distance, d, 1e-12 * (1 + d) + 1e-9 * d);

    rrrt::geometry::ContactRequest req;
    req.eps = 1e-3;
    rrrt::geometry::ContactResult ct;
    backend->contacts(c.pose, req, ct);
    EXPECT_EQ(ct.in_collision, c.truth.in_collision);
    for (const auto& p : ct.pairs) {
      EXPECT_TRUE(p.normal.allFinite());
      EXPECT_TRUE(std::isfinite(p.separation));
      if (!ct.in_collision) {
        EXPECT_NE(p.exact_side, 0);
      }
    }
    // A free case within eps of contact has at least one certified pair.
    if (!c.truth.in_collision && d < 1e-4) {
      EXPECT_FALSE(ct.pairs.empty());
    }
  }
}

}  // namespace

#include "geometry/disp.h"

#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

using rrrt::geometry::DispMetric;
using rrrt::geometry::Pose;
using rrrt::geometry::TriangleMesh;
using V = Eigen::Vector3d;

TriangleMesh box_mesh(const V& lo, const V& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  // 12 triangles (orientation irrelevant for DISP).
  const int f[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                        {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  for (const auto& t : f) m.triangles.push_back({t[0], t[1], t[2]});
  return m;
}

TriangleMesh random_mesh(std::mt19937_64& rng, int n, double sx, double sy, double sz) {
  std::normal_distribution<double> g(0, 1);
  TriangleMesh m;
  for (int i = 0; i < n; ++i) {
    // In sequence: the order of a call's argument evaluations is unspecified
    // (gcc and clang differ), and the mesh must be the same with both.
    const double x = sx * g(rng);
    const double y = sy * g(rng);
    const double z = sz * g(rng);
    m.vertices.emplace_back(x, y, z);
  }
  for (int i = 0; i + 2 < n; i += 3) m.triangles.push_back({i, i + 1, i + 2});
  return m;
}

Pose random_pose(std::mt19937_64& rng, double spread) {
  std::normal_distribution<double> g(0, 1);
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return Pose(V(spread * g(rng), spread * g(rng), spread * g(rng)), q);
}

TEST(Disp, PureTranslationEqualsItsLength) {
  const DispMetric d(box_mesh(V(-1, -2, -3), V(4, 2, 1)));
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, V(1, 2, 3).normalized()));
  const Pose a(V(1, 2, 3), q);
  const Pose b(V(1, 2, 3) + V(3, -4, 12), q);
  EXPECT_NEAR(d.distance(a, b), 13.0, 1e-12);
  EXPECT_NEAR(d.distance(Pose(), Pose(V(0, 0, 2.5), Eigen::Quaterniond::Identity())), 2.5, 0);
}

TEST(Disp, RotationAboutAnAxisThroughTheHullIsAnalytic) {
  // Cube [-1,1]^3 rotating by theta about z through the origin: the vertical
  // edges are farthest from the axis (sqrt 2): DISP = 2 sin(theta/2) sqrt(2).
  const DispMetric d(box_mesh(V(-1, -1, -1), V(1, 1, 1)));
  for (double theta : {1e-6, 0.3, 1.0, 2.5, M_PI}) {
    const Pose b(V::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(theta, V::UnitZ())));
    EXPECT_NEAR(d.distance(Pose(), b), 2 * std::sin(theta / 2) * std::sqrt(2.0), 1e-12) << theta;
  }
  // An axis through o = (1, 0, 0) (a point of the cube's face), direction y:
  // pose x -> R (x - o) + o. Farthest corners from that axis are at x = -1,
  // |(x - 1, z)| = sqrt(4 + 1).
  const V o(1, 0, 0);
  for (double theta : {0.2, 1.3}) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(theta, V::UnitY()));
    const Pose b(o - q * o, q);
    EXPECT_NEAR(d.distance(Pose(), b), 2 * std::sin(theta / 2) * std::sqrt(5.0), 1e-12) << theta;
  }
}

TEST(Disp, SymmetryAndTriangleInequalityOnRandomPairs) {
  std::mt19937_64 rng(42);
  const DispMetric d(random_mesh(rng, 300, 3, 1, 0.5));
  for (int i = 0; i < 2000; ++i) {
    const Pose a = random_pose(rng, 5), b = random_pose(rng, 5), c = random_pose(rng, 5);
    const double ab = d.distance(a, b);
    EXPECT_EQ(ab, d.distance(b, a));  // bit for bit
    EXPECT_LE(d.distance(a, c), ab + d.distance(b, c) + 1e-12);
    EXPECT_EQ(d.distance(a, a), 0.0);
  }
}

TEST(Disp, EqualsBruteForceOverAllMeshVertices) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    // 402 vertices, all in a triangle: DISP covers the robot's referenced
    // vertices only, so an unreferenced one (vertex 399 of 400, found by the
    // clang sanitizer build) must not enter the brute force either.
    const TriangleMesh mesh = random_mesh(rng, 402, 1 + trial, 2, 0.3);
    const DispMetric d(mesh);
    EXPECT_LT(d.hull_vertices().size(), mesh.vertices.size());
    for (int i = 0; i < 500; ++i) {
      const Pose a = random_pose(rng, 3), b = random_pose(rng, 3);
      const double exact = rrrt::geometry::disp_brute_force(mesh.vertices, a, b);
      EXPECT_NEAR(d.distance(a, b), exact, 1e-12 * (1 + exact));
    }
  }
}

// distance() skips clusters of hull vertices whose bound cannot reach the
// largest displacement found: on a hull of 1,500 vertices (an ellipsoid's
// surface, every point a vertex) it gives the plain maximum over every
// vertex, bit for bit, for large motions, pure turns and motions near
// rounding (1e-9 of the size, far from the origin), and the capped distance
// agrees with it.
TEST(Disp, ClusterSkippingKeepsTheExactMaximum) {
  std::mt19937_64 rng(23);
  std::normal_distribution<double> normal;
  std::vector<V> points;
  for (int i = 0; i < 1500; ++i) {
    V p(normal(rng), normal(rng), normal(rng));
    points.push_back(p.normalized().cwiseProduct(V(3, 1, 0.5)) + V(0.7, -0.2, 0.1));
  }
  const DispMetric d = DispMetric::from_points(points);
  ASSERT_GT(d.hull_vertices().size(), 1000u);
  auto plain = [&](const Pose& a, const Pose& b) {
    const Eigen::Matrix3d m = a.rotation.toRotationMatrix() - b.rotation.toRotationMatrix();
    const V dt = a.translation - b.translation;
    double best = 0;
    for (const V& p : d.hull_vertices()) {
      const double dx = m(0, 0) * p.x() + m(0, 1) * p.y() + m(0, 2) * p.z() + dt.x();
      const double dy = m(1, 0) * p.x() + m(1, 1) * p.y() + m(1, 2) * p.z() + dt.y();
      const double dz = m(2, 0) * p.x() + m(2, 1) * p.y() + m(2, 2) * p.z() + dt.z();
      best = std::max(best, dx * dx + dy * dy + dz * dz);
    }
    return std::sqrt(best);
  };
  for (int i = 0; i < 3000; ++i) {
    Pose a = random_pose(rng, 4), b = random_pose(rng, 4);
    if (i % 3 == 1) b.translation = a.translation;  // a pure turn
    if (i % 3 == 2) {                               // a tiny motion far from the origin
      a.translation += V(1e4, -1e4, 1e4);
      b = Pose(a.translation + V(1e-9, 2e-9, 0),
               (a.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(1e-9, V::UnitZ()))).normalized());
    }
    const double exact = plain(a, b);
    ASSERT_EQ(d.distance(a, b), exact) << i;
    EXPECT_EQ(d.distance_capped(a, b, exact), exact) << i;
    EXPECT_GT(d.distance_capped(a, b, exact * 0.999), exact * 0.999) << i;
  }
}

// scaled(): DISP of the robot shrunk about its origin (the search metric of
// ranged-rrt) without a new hull or design: the same distances as a metric
// built from the scaled points, to rounding, and valid embedding bounds.
TEST(Disp, ScaledMetricIsTheShrunkRobotsDisp) {
  std::mt19937_64 rng(29);
  const DispMetric d(random_mesh(rng, 300, 2, 1, 0.5));
  for (const double f : {0.02, 0.5, 3.0}) {
    const DispMetric s = d.scaled(f);
    std::vector<V> points = d.hull_vertices();
    for (V& p : points) p *= f;
    const DispMetric rebuilt = DispMetric::from_points(points);
    EXPECT_DOUBLE_EQ(s.radius(), f * d.radius());
    for (int i = 0; i < 300; ++i) {
      const Pose a = random_pose(rng, 2), b = random_pose(rng, 2);
      const double exact = s.distance(a, b);
      EXPECT_NEAR(exact, rebuilt.distance(a, b), 1e-12 * (1 + exact)) << f << " " << i;
      EXPECT_NEAR(exact, rrrt::geometry::disp_brute_force(points, a, b), 1e-12 * (1 + exact)) << f << " " << i;
      EXPECT_LE(s.lower_bound(a, b), exact) << f << " " << i;
      EXPECT_GE(s.upper_bound(a, b), exact) << f << " " << i;
    }
  }
  EXPECT_THROW(d.scaled(0), rrrt::InputError);
  EXPECT_THROW(d.scaled(std::nan("")), rrrt::InputError);
}

TEST(Disp, BoundsBracketTheExactValue) {
  std::mt19937_64 rng(9);
  const DispMetric d(random_mesh(rng, 200, 4, 1, 1));
  std::normal_distribution<double> g(0, 1);
  for (int i = 0; i < 5000; ++i) {
    Pose a = random_pose(rng, 10);
    Pose b;
    switch (i % 4) {
      case 0: b = random_pose(rng, 10); break;
      case 1: b = Pose(a.translation + 1e-7 * V(g(rng), g(rng), g(rng)), a.rotation); break;
      case 2:
        b = Pose(a.translation, (a.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(1e-8, V::UnitX()))).normalized());
        break;
      default: {  // far from the origin, small move
        a.translation += V(1e6, -1e6, 1e6);
        b = Pose(a.translation + V(1e-3, 0, 0),
                 (a.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(1e-4, V::UnitY()))).normalized());
      }
    }
    const double exact = d.distance(a, b);
    EXPECT_LE(d.lower_bound(a, b), exact) << i;
    EXPECT_GE(d.upper_bound(a, b), exact) << i;
    // The embedding's RMS bound: DISP <= kappa E + slack.
    EXPECT_LE(exact, d.embedding_distortion() * d.lower_bound(a, b) * (1 + 1e-9) + d.embedding_slack() + 1e-9) << i;
  }
}

TEST(Disp, CappedDistanceAgreesBelowTheCap) {
  std::mt19937_64 rng(13);
  const DispMetric d(random_mesh(rng, 200, 2, 2, 1));
  for (int i = 0; i < 2000; ++i) {
    const Pose a = random_pose(rng, 2), b = random_pose(rng, 2);
    const double exact = d.distance(a, b);
    const double cap = exact * (i % 2 ? 1.3 : 0.7);
    const double capped = d.distance_capped(a, b, cap);
    if (exact <= cap) {
      EXPECT_EQ(capped, exact);
    } else {
      EXPECT_GT(capped, cap);
    }
    EXPECT_EQ(d.distance_capped(a, b, exact), exact);  // at the cap exactly: the value itself
  }
}

TEST(Disp, EmbeddingDistanceIsTheLowerBound) {
  std::mt19937_64 rng(17);
  const DispMetric d(random_mesh(rng, 100, 1, 3, 2));
  for (int i = 0; i < 500; ++i) {
    const Pose a = random_pose(rng, 2), b = random_pose(rng, 2);
    const auto ea = d.embed(a), eb = d.embed(b);
    double e2 = 0;
    for (std::size_t k = 0; k < ea.size(); ++k) e2 += (ea[k] - eb[k]) * (ea[k] - eb[k]);
    EXPECT_NEAR(std::sqrt(e2), d.lower_bound(a, b), 1e-9);
  }
}

TEST(Disp, CubeDesignIsUniformAndDistortionIsTwo) {
  // The 8 cube corners are their own D-optimal design: u^T C^-1 u = 3, kappa = 2.
  const DispMetric d(box_mesh(V(-1, -1, -1), V(1, 1, 1)));
  EXPECT_EQ(d.hull_vertices().size(), 8u);
  EXPECT_NEAR(d.embedding_distortion(), 2.0, 1e-6);
  EXPECT_NEAR(d.center().norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.radius(), std::sqrt(3.0), 1e-15);
  EXPECT_EQ(d.embedding_slack(), 0.0);
}

TEST(Disp, DistortionStaysNearTwoForElongatedRobots) {
  std::mt19937_64 rng(23);
  const DispMetric d(random_mesh(rng, 500, 20, 1, 0.2));
  EXPECT_LT(d.embedding_distortion(), 2.1);
}

TEST(Disp, DegenerateRobots) {
  // A point robot: DISP is the displacement of that point.
  const DispMetric point = DispMetric::from_points({V(1, 0, 0), V(1, 0, 0)});
  const Pose r(V(0, 0, 1), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, V::UnitZ())));
  EXPECT_NEAR(point.distance(Pose(), r), (V(0, 1, 1) - V(1, 0, 0)).norm(), 1e-15);
  EXPECT_LE(point.lower_bound(Pose(), r), point.distance(Pose(), r));
  EXPECT_GE(point.upper_bound(Pose(), r), point.distance(Pose(), r));
  // A segment along x: rotating about x moves nothing (a pseudo-metric).
  const DispMetric seg = DispMetric::from_points({V(-1, 0, 0), V(0, 0, 0), V(2, 0, 0)});
  EXPECT_EQ(seg.hull_vertices().size(), 2u);
  const Pose rx(V::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(1.0, V::UnitX())));
  EXPECT_NEAR(seg.distance(Pose(), rx), 0.0, 1e-15);
  const Pose rz(V::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(1.0, V::UnitZ())));
  EXPECT_NEAR(seg.distance(Pose(), rz), 2 * std::sin(0.5) * 2, 1e-12);
  // A flat square: bounds still bracket, with the flat direction's slack.
  const DispMetric flat = DispMetric::from_points({V(0, 0, 0), V(1, 0, 0), V(1, 1, 0), V(0, 1, 0), V(0.5, 0.5, 0)});
  EXPECT_EQ(flat.hull_vertices().size(), 4u);
  std::mt19937_64 rng(1);
  for (int i = 0; i < 500; ++i) {
    const Pose a = random_pose(rng, 1), b = random_pose(rng, 1);
    for (const DispMetric* m : {&point, &seg, &flat}) {
      const double x = m->distance(a, b);
      EXPECT_LE(m->lower_bound(a, b), x);
      EXPECT_GE(m->upper_bound(a, b), x);
    }
  }
}

TEST(Disp, EmptyRobotThrows) { EXPECT_THROW(DispMetric{TriangleMesh{}}, rrrt::InputError); }

TEST(Disp, OnlyReferencedVerticesCount) {
  TriangleMesh m = box_mesh(V(0, 0, 0), V(1, 1, 1));
  m.vertices.emplace_back(100, 100, 100);  // unreferenced
  const DispMetric d(m);
  EXPECT_EQ(d.hull_vertices().size(), 8u);
}

}  // namespace

namespace {

TEST(Disp, AnchorsAreSpreadHullVerticesAndBoundDispFromBelow) {
  std::mt19937_64 rng(31);
  const TriangleMesh mesh = random_mesh(rng, 300, 5, 1, 0.5);
  const DispMetric d(mesh);
  const auto anchors = d.anchors(4);
  ASSERT_EQ(anchors.size(), 4u);
  for (const auto& a : anchors)
    EXPECT_NE(std::find(d.hull_vertices().begin(), d.hull_vertices().end(), a), d.hull_vertices().end());
  // The first is the farthest from the centre; the second the farthest from it.
  double far = 0;
  for (const auto& p : d.hull_vertices()) far = std::max(far, (p - d.center()).norm());
  EXPECT_EQ((anchors[0] - d.center()).norm(), far);
  double far2 = 0;
  for (const auto& p : d.hull_vertices()) far2 = std::max(far2, (p - anchors[0]).norm());
  EXPECT_EQ((anchors[1] - anchors[0]).norm(), far2);
  for (int i = 0; i < 1000; ++i) {
    const Pose a = random_pose(rng, 3), b = random_pose(rng, 3);
    double bound = 0;
    for (const auto& p : anchors) bound = std::max(bound, (a.apply(p) - b.apply(p)).norm());
    EXPECT_LE(bound, d.distance(a, b) * (1 + 1e-12) + 1e-12);
  }
  // More anchors than vertices: every vertex once.
  const DispMetric tri = DispMetric::from_points({V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)});
  EXPECT_EQ(tri.anchors(8).size(), 3u);
  EXPECT_TRUE(tri.anchors(0).empty());
}

}  // namespace

// Distance and contact queries of the exact backend ("cgal").
#include "geometry/collision_backend.h"
#include "geometry/contact_constraint.h"
#include "geometry/exact_reference.h"
#include "geometry/triangle_distance.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <set>
#include <thread>

namespace {

using namespace rrrt::geometry;
using V = Eigen::Vector3d;

TriangleMesh make_mesh(std::vector<V> v, std::vector<TriangleMesh::Triangle> t) {
  TriangleMesh m;
  m.vertices = std::move(v);
  m.triangles = std::move(t);
  return m;
}

TriangleMesh box(const V& lo, const V& hi) {
  std::vector<V> v;
  for (int i = 0; i < 8; ++i)
    v.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  return make_mesh(v, {{0, 2, 1},
                       {1, 2, 3},
                       {4, 5, 6},
                       {5, 7, 6},
                       {0, 1, 4},
                       {1, 5, 4},
                       {2, 6, 3},
                       {3, 6, 7},
                       {0, 4, 2},
                       {2, 4, 6},
                       {1, 3, 5},
                       {3, 7, 5}});
}

/// A soup of random triangles in a ball of `radius` around `center`, some degenerate.
TriangleMesh random_soup(std::mt19937_64& rng, int n, const V& center, double radius, double size) {
  std::uniform_real_distribution<double> u(-1, 1);
  TriangleMesh m;
  for (int i = 0; i < n; ++i) {
    const V c = center + radius * V(u(rng), u(rng), u(rng));
    V a = c + size * V(u(rng), u(rng), u(rng)), b = c + size * V(u(rng), u(rng), u(rng)),
      d = c + size * V(u(rng), u(rng), u(rng));
    if (i % 11 == 5) d = b;              // a segment
    if (i % 13 == 7) d = 0.5 * (a + b);  // collinear
    const int k = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), {a, b, d});
    m.triangles.push_back({k, k + 1, k + 2});
  }
  return m;
}

Pose random_pose(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  q.normalize();
  return Pose(spread * V(u(rng), u(rng), u(rng)), q);
}

/// The pose reached by a twist (the convention of contact_constraint.h).
Pose twisted(const Pose& pose, const Twist& xi) {
  const V w = xi.tail<3>();
  Eigen::Quaterniond dq = Eigen::Quaterniond::Identity();
  if (w.norm() > 0) dq = Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()));
  return Pose(pose.translation + xi.head<3>(), (dq * pose.rotation).normalized());
}

/// Triangle `t` of `mesh` with its corners posed.
TriangleCorners posed_corners(const TriangleMesh& mesh, std::size_t t, const Pose& pose) {
  TriangleCorners c;
  for (int k = 0; k < 3; ++k) c[static_cast<std::size_t>(k)] = pose.apply(mesh.corner(t, k));
  return c;
}

double posed_triangle_distance(const Scene& scene, const Pose& pose, int robot_triangle, const V& x) {
  return (closest_point_on_triangle(x, posed_corners(scene.robot, static_cast<std::size_t>(robot_triangle), pose)) - x)
      .norm();
}

TEST(Distance, MatchesBruteForceOnRandomSoups) {
  std::mt19937_64 rng(11);
  int free_cases = 0, colliding = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Scene scene;
    scene.robot = random_soup(rng, 15, V::Zero(), 0.6, 0.4);
    scene.obstacles.push_back(random_soup(rng, 25, V(0.5, 0, 0), 1.5, 0.5));
    scene.obstacles.push_back(random_soup(rng, 10, V(-2, 0, 0), 0.5, 0.3));
    const auto backend = make_collision_backend("cgal", scene);
    ASSERT_TRUE(backend->capabilities().distance);
    for (int k = 0; k < 10; ++k) {
      const Pose pose = random_pose(rng, 2.5);
      const ExactReference truth = exact_reference(scene, pose, /*containment=*/false);
      DistanceResult r;
      backend->distance(pose, DistanceRequest{}, r);
      const double d = std::sqrt(truth.squared_distance);
      EXPECT_EQ(r.distance == 0, truth.in_collision) << trial << "/" << k;
      EXPECT_NEAR(r.distance, d, 1e-12 + 1e-9 * d) << trial << "/" << k;
      (truth.in_collision ? colliding : free_cases)++;
      if (truth.in_collision) continue;
      EXPECT_EQ(r.guarantee, Guarantee::Exact);
      EXPECT_NEAR((r.robot_point - r.obstacle_point).norm(), r.distance, 1e-12 + 1e-9 * d);
      ASSERT_GE(r.pair.robot_triangle, 0);
      EXPECT_LT(posed_triangle_distance(scene, pose, r.pair.robot_triangle, r.robot_point), 1e-12);
    }
  }
  EXPECT_GT(free_cases, 20);
  EXPECT_GT(colliding, 10);
}

TEST(Distance, UpperBoundGivesLowerBound) {
  Scene scene;
  scene.robot = box(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  scene.obstacles.push_back(box(V(2, -1, -1), V(3, 1, 1)));
  const auto backend = make_collision_backend("cgal", scene);
  DistanceResult r;
  backend->distance(Pose(), DistanceRequest{}, r);
  EXPECT_NEAR(r.distance, 1.5, 1e-15);
  DistanceRequest capped;
  capped.upper_bound = 1.0;
  backend->distance(Pose(), capped, r);
  EXPECT_GE(r.distance, 1.0);
  EXPECT_EQ(r.guarantee, Guarantee::LowerBound);
}

TEST(Distance, ZeroExactlyWhenTouching) {
  Scene scene;
  scene.robot = box(V(-0.5, -0.5, 0), V(0.5, 0.5, 1));
  scene.obstacles.push_back(make_mesh({V(-2, -2, 0), V(2, -2, 0), V(0, 3, 0)}, {{0, 1, 2}}));
  const auto backend = make_collision_backend("cgal", scene);
  DistanceResult r;
  backend->distance(Pose(), DistanceRequest{}, r);
  EXPECT_EQ(r.distance, 0.0);
  backend->distance(Pose(V(0, 0, 1e-300), Eigen::Quaterniond::Identity()), DistanceRequest{}, r);
  EXPECT_GT(r.distance, 0.0);
  EXPECT_LE(r.distance, 1e-299);
}

Scene box_on_plane(double gap) {
  Scene scene;
  scene.robot = box(V(-0.5, -0.5, 0), V(0.5, 0.5, 1));
  // One big triangle: its edges are far from the box.
  scene.obstacles.push_back(make_mesh({V(-10, -10, -gap), V(10, -10, -gap), V(0, 10, -gap)}, {{0, 1, 2}}));
  return scene;
}

TEST(Contacts, BoxRestingOnPlaneGivesFourVertexFacePairs) {
  const Scene scene = box_on_plane(1e-4);
  const auto backend = make_collision_backend("cgal", scene);
  ASSERT_TRUE(backend->capabilities().contacts);
  ContactRequest req;
  req.eps = 1e-3;
  ContactResult r;
  backend->contacts(Pose(), req, r);
  EXPECT_FALSE(r.in_collision);
  ASSERT_EQ(r.pairs.size(), 4u);
  std::set<int> vertices;
  for (const auto& c : r.pairs) {
    EXPECT_EQ(c.kind, FeatureKind::VertexFace);
    EXPECT_EQ(c.exact_side, 1);  // above the counter-clockwise (normal +z) face
    EXPECT_TRUE(c.normal.isApprox(V::UnitZ()));
    EXPECT_NEAR(c.separation, 1e-4, 1e-15);
    EXPECT_NEAR(c.robot_point.z(), 0, 1e-15);
    EXPECT_NEAR(c.obstacle_point.z(), -1e-4, 1e-15);
    vertices.insert(c.robot_feature[0]);
  }
  EXPECT_EQ(vertices, (std::set<int>{0, 1, 2, 3}));  // the bottom corners (z = lo)
}

TEST(Contacts, AKnownFreePoseSkipsOnlyTheCollisionCheck) {
  const Scene scene = box_on_plane(1e-4);
  const auto backend = make_collision_backend("cgal", scene);
  ContactRequest req;
  req.eps = 1e-3;
  ContactResult checked, vouched;
  backend->contacts(Pose(), req, checked);
  req.known_free = true;
  backend->contacts(Pose(), req, vouched);
  EXPECT_FALSE(vouched.in_collision);
  EXPECT_EQ(vouched.status, QueryStatus::Decided);
  ASSERT_EQ(vouched.pairs.size(), checked.pairs.size());
  for (std::size_t i = 0; i < checked.pairs.size(); ++i) {
    EXPECT_EQ(vouched.pairs[i].robot_feature, checked.pairs[i].robot_feature);
    EXPECT_EQ(vouched.pairs[i].separation, checked.pairs[i].separation);
  }
  EXPECT_LT(vouched.tests, checked.tests);  // the collision walk's tests are not made
  // Without the flag a colliding pose is still reported as colliding.
  req.known_free = false;
  ContactResult sunk;
  backend->contacts(Pose(V(0, 0, -0.5), Eigen::Quaterniond::Identity()), req, sunk);
  EXPECT_TRUE(sunk.in_collision);
}

TEST(Contacts, SideOfAFlippedFaceIsExactAndNormalStillPointsToTheRobot) {
  Scene scene = box_on_plane(1e-4);
  std::swap(scene.obstacles[0].triangles[0][1], scene.obstacles[0].triangles[0][2]);
  const auto backend = make_collision_backend("cgal", scene);
  ContactResult r;
  backend->contacts(Pose(), ContactRequest{}, r);
  ASSERT_EQ(r.pairs.size(), 4u);
  for (const auto& c : r.pairs) {
    EXPECT_EQ(c.exact_side, -1);
    EXPECT_TRUE(c.normal.isApprox(V::UnitZ()));
    EXPECT_GT(c.separation, 0);
  }
}

TEST(Contacts, CrossedEdgesGiveOneEdgeEdgePair) {
  const double gap = 1e-5;
  Scene scene;
  scene.robot = make_mesh({V(-1, 0, gap), V(1, 0, gap), V(0, 0, 1)}, {{0, 1, 2}});
  scene.obstacles.push_back(make_mesh({V(0, -1, 0), V(0, 1, 0), V(0, 0, -1)}, {{0, 1, 2}}));
  const auto backend = make_collision_backend("cgal", scene);
  ContactRequest req;
  req.eps = 1e-3;
  ContactResult r;
  backend->contacts(Pose(), req, r);
  ASSERT_EQ(r.pairs.size(), 1u);
  const ContactPair& c = r.pairs[0];
  EXPECT_EQ(c.kind, FeatureKind::EdgeEdge);
  EXPECT_NE(c.exact_side, 0);
  EXPECT_TRUE(c.normal.isApprox(V::UnitZ()));  // from the obstacle edge up to the robot edge
  EXPECT_NEAR(c.separation, gap, 1e-15);
  EXPECT_TRUE(c.robot_point.isApprox(V(0, 0, gap)));
  EXPECT_NEAR(c.obstacle_point.norm(), 0, 1e-15);
  EXPECT_EQ(std::set<int>(c.robot_feature.begin(), c.robot_feature.begin() + 2), (std::set<int>{0, 1}));
  EXPECT_EQ(std::set<int>(c.obstacle_feature.begin(), c.obstacle_feature.begin() + 2), (std::set<int>{0, 1}));
}

TEST(Contacts, RobotFaceAboveObstacleApexIsFaceVertex) {
  const double gap = 2e-4;
  Scene scene;
  // Counter-clockwise seen from above: normal +z; the obstacle apex is below it.
  scene.robot = make_mesh({V(-1, -1, gap), V(1, -1, gap), V(0, 1, gap)}, {{0, 1, 2}});
  scene.obstacles.push_back(make_mesh({V(0, 0, 0), V(-0.3, -0.3, -0.5), V(0.3, -0.3, -0.5), V(0, 0.4, -0.5)},
                                      {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}));
  const auto backend = make_collision_backend("cgal", scene);
  ContactResult r;
  backend->contacts(Pose(), ContactRequest{}, r);
  ASSERT_EQ(r.pairs.size(), 1u);
  const ContactPair& c = r.pairs[0];
  EXPECT_EQ(c.kind, FeatureKind::FaceVertex);
  EXPECT_EQ(c.exact_side, -1);                 // the apex is on the face's negative side
  EXPECT_TRUE(c.normal.isApprox(V::UnitZ()));  // from the obstacle apex up to the robot face
  EXPECT_NEAR(c.separation, gap, 1e-15);
  EXPECT_TRUE(c.robot_point.isApprox(V(0, 0, gap)));
  EXPECT_EQ(c.obstacle_feature[0], 0);
  // The constraint: raising the robot (v = +z) increases g at rate 1.
  const TwistGradient j = contact_jacobian(c, Pose());
  EXPECT_NEAR(j[2], 1, 1e-12);
  Twist down = Twist::Zero();
  down[2] = -2 * gap;
  EXPECT_LT(linearized_separation(c, Pose(), down), 0);
  EXPECT_LT(contact_separation(c, scene, Pose(V(0, 0, -2 * gap), Eigen::Quaterniond::Identity())), 0);
}

TEST(Contacts, VertexNearConvexEdgeIsVertexEdge) {
  Scene scene;
  // A tetrahedron whose apex points at the top front edge of a box, from outside.
  const V apex(0.5, -1e-4, 1 + 1e-4);
  scene.robot = make_mesh({apex, apex + V(-0.3, -0.5, 0.5), apex + V(0.3, -0.5, 0.5), apex + V(0, -0.6, 0.1)},
                          {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  scene.obstacles.push_back(box(V(0, 0, 0), V(1, 1, 1)));
  const auto backend = make_collision_backend("cgal", scene);
  ContactResult r;
  backend->contacts(Pose(), ContactRequest{}, r);
  ASSERT_FALSE(r.pairs.empty());
  EXPECT_EQ(r.pairs[0].kind, FeatureKind::VertexEdge);
  EXPECT_NEAR(r.pairs[0].separation, std::sqrt(2.0) * 1e-4, 1e-12);
  EXPECT_TRUE(r.pairs[0].normal.isApprox(V(0, -1, 1).normalized(), 1e-9));
}

TEST(Contacts, LinearizedConstraintPredictsTheSignAfterASmallTwist) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01;
  Scene scene;
  scene.robot = box(V(-0.5, -0.4, 0), V(0.6, 0.5, 0.8));
  scene.obstacles.push_back(
      make_mesh({V(-3, -3, 0), V(3, -3, 0), V(3, 3, 0.3), V(-3, 3, 0.3)}, {{0, 1, 2}, {0, 2, 3}}));
  scene.obstacles.push_back(box(V(0.7, -1, 0), V(1.5, 1, 1.5)));
  const auto backend = make_collision_backend("cgal", scene);
  int checked = 0, kinds_seen = 0;
  std::set<FeatureKind> kinds;
  for (int trial = 0; trial < 40; ++trial) {
    // A pose near contact: tilted a little, lifted just above the slope.
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * n01(rng), V(n01(rng), n01(rng), n01(rng)).normalized()));
    Pose pose(V(0.1 * n01(rng), 0.1 * n01(rng), 0.0), q);
    DistanceResult d;
    // Lift until free, then settle to within 1e-3 of contact.
    for (int k = 0; k < 60 && backend->in_collision(pose); ++k) pose.translation.z() += 0.02;
    backend->distance(pose, DistanceRequest{}, d);
    pose.translation.z() -= 0.9 * d.distance;
    if (backend->in_collision(pose)) continue;
    ContactRequest req;
    req.eps = 0.05;
    ContactResult r;
    backend->contacts(pose, req, r);
    for (const ContactPair& c : r.pairs) {
      EXPECT_TRUE(c.normal.allFinite());
      EXPECT_NEAR(c.normal.norm(), 1, 1e-12);
      EXPECT_NEAR(contact_separation(c, scene, pose), c.separation, 1e-9);
      kinds.insert(c.kind);
      if (c.kind != FeatureKind::VertexFace && c.kind != FeatureKind::FaceVertex && c.kind != FeatureKind::EdgeEdge)
        continue;
      for (int k = 0; k < 20; ++k) {
        Twist xi;
        for (int i = 0; i < 6; ++i) xi[i] = n01(rng);
        xi *= 1e-3;
        const double lin = linearized_separation(c, pose, xi);
        const double actual = contact_separation(c, scene, twisted(pose, xi));
        // Second-order remainder: |xi|^2 times the robot's size (about 2).
        if (std::abs(lin) < 4 * xi.squaredNorm()) continue;
        EXPECT_EQ(lin > 0, actual > 0) << feature_kind_name(c.kind) << " lin " << lin << " actual " << actual;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_TRUE(kinds.count(FeatureKind::VertexFace));
  EXPECT_TRUE(kinds.count(FeatureKind::EdgeEdge));
  (void)kinds_seen;
}

TEST(Contacts, DegenerateTrianglesNeverGiveNaN) {
  std::mt19937_64 rng(3);
  Scene scene;
  scene.robot = random_soup(rng, 30, V::Zero(), 0.5, 0.3);
  scene.obstacles.push_back(random_soup(rng, 40, V::Zero(), 1.0, 0.4));
  const auto backend = make_collision_backend("cgal", scene);
  std::size_t pairs = 0;
  for (int k = 0; k < 30; ++k) {
    const Pose pose = random_pose(rng, 1.0);
    ContactRequest req;
    req.eps = 0.1;
    ContactResult r;
    backend->contacts(pose, req, r);
    for (const auto& c : r.pairs) {
      EXPECT_TRUE(c.normal.allFinite());
      EXPECT_NEAR(c.normal.norm(), 1, 1e-12);
      EXPECT_TRUE(std::isfinite(c.separation));
      EXPECT_GE(c.separation, 0);
      EXPECT_LE(c.separation, req.eps);
      EXPECT_TRUE(c.robot_point.allFinite() && c.obstacle_point.allFinite());
      if (!r.in_collision) {
        EXPECT_NE(c.exact_side, 0);
      }
    }
    pairs += r.pairs.size();
  }
  EXPECT_GT(pairs, 0u);
}

/// Whether `pairs` holds a pair of `vertex` (a robot vertex when
/// robot_vertex, else an obstacle one) with a feature of the other side's
/// triangle `corners`.
bool has_vertex_pair(const std::vector<ContactPair>& pairs, int vertex, bool robot_vertex,
                     const TriangleMesh::Triangle& corners) {
  for (const ContactPair& c : pairs) {
    const bool kind_ok = robot_vertex ? (c.kind == FeatureKind::VertexFace || c.kind == FeatureKind::VertexEdge ||
                                         c.kind == FeatureKind::VertexVertex)
                                      : (c.kind == FeatureKind::FaceVertex || c.kind == FeatureKind::EdgeVertex ||
                                         c.kind == FeatureKind::VertexVertex);
    const auto& mine = robot_vertex ? c.robot_feature : c.obstacle_feature;
    const auto& theirs = robot_vertex ? c.obstacle_feature : c.robot_feature;
    if (!kind_ok || mine[0] != vertex) continue;
    bool inside = true;
    for (int id : theirs) inside = inside && (id == kNone || id == corners[0] || id == corners[1] || id == corners[2]);
    if (inside) return true;
  }
  return false;
}

bool proper_triangle(const TriangleCorners& t) {
  return (t[1] - t[0]).cross(t[2] - t[0]).norm() > 1e-6 * (t[1] - t[0]).norm() * (t[2] - t[0]).norm();
}

// The contact query skips features outside a triangle's grown bounds or
// plane before computing closest points: no vertex within eps of a
// triangle may be lost that way (brute force over every vertex and triangle).
TEST(Contacts, EveryVertexWithinEpsOfATriangleHasAPair) {
  std::mt19937_64 rng(5);
  Scene scene;
  scene.robot = random_soup(rng, 30, V::Zero(), 0.5, 0.3);
  scene.obstacles.push_back(random_soup(rng, 40, V::Zero(), 1.0, 0.4));
  const TriangleMesh& robot = scene.robot;
  const TriangleMesh& obstacle = scene.obstacles[0];
  const auto backend = make_collision_backend("cgal", scene);
  int checked = 0;
  for (int k = 0; k < 300; ++k) {
    const Pose pose = random_pose(rng, 1.0);
    ContactRequest req;
    req.eps = 0.15;
    req.max_pairs = 1000000;
    ContactResult r;
    backend->contacts(pose, req, r);
    if (r.in_collision) continue;
    for (std::size_t rt = 0; rt < robot.triangles.size(); ++rt) {
      const TriangleCorners a = posed_corners(robot, rt, pose);
      if (!proper_triangle(a)) continue;
      for (std::size_t ot = 0; ot < obstacle.triangles.size(); ++ot) {
        const TriangleCorners b = posed_corners(obstacle, ot, Pose());
        if (!proper_triangle(b)) continue;
        for (int j = 0; j < 3; ++j) {
          const std::size_t js = static_cast<std::size_t>(j);
          if ((closest_point_on_triangle(a[js], b) - a[js]).norm() < req.eps * (1 - 1e-6)) {
            ++checked;
            EXPECT_TRUE(has_vertex_pair(r.pairs, robot.triangles[rt][js], true, obstacle.triangles[ot]))
                << "pose " << k << ", robot vertex " << robot.triangles[rt][js] << ", obstacle triangle " << ot;
          }
          if ((closest_point_on_triangle(b[js], a) - b[js]).norm() < req.eps * (1 - 1e-6)) {
            ++checked;
            EXPECT_TRUE(has_vertex_pair(r.pairs, obstacle.triangles[ot][js], false, robot.triangles[rt]))
                << "pose " << k << ", obstacle vertex " << obstacle.triangles[ot][js] << ", robot triangle " << rt;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 200);
}

/// `mesh` with `shift` unused vertices first (its triangles renumbered).
TriangleMesh shifted(TriangleMesh mesh, int shift) {
  mesh.vertices.insert(mesh.vertices.begin(), static_cast<std::size_t>(shift), V(50, 50, 50));
  for (auto& t : mesh.triangles)
    for (int& v : t) v += shift;
  return mesh;
}

// Pairs are ordered by feature keys packed in 16 bits each when they fit,
// compared in full otherwise: both must give the same pairs in the same
// order, ties in separation included (the same scenes with 70,000 unused
// vertices first in every mesh).
TEST(Contacts, SameAnswersWithVertexIdsAbove16Bits) {
  constexpr int kShift = 70000;
  std::mt19937_64 rng(9);
  std::vector<Scene> scenes(2);
  scenes[0].robot = random_soup(rng, 30, V::Zero(), 0.5, 0.3);
  scenes[0].obstacles.push_back(random_soup(rng, 40, V::Zero(), 1.0, 0.4));
  scenes[1] = box_on_plane(1e-4);                                       // equal separations: ordered by key
  scenes[1].obstacles.push_back(box(V(0.6, -0.5, 0), V(1.6, 0.5, 1)));  // shared edges and vertices
  auto shift = [](int id) { return id == kNone ? kNone : id + kShift; };
  std::size_t compared = 0;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    Scene large = scenes[s];
    large.robot = shifted(large.robot, kShift);
    for (TriangleMesh& m : large.obstacles) m = shifted(m, kShift);
    const auto a = make_collision_backend("cgal", scenes[s]);
    const auto b = make_collision_backend("cgal", large);
    for (int k = 0; k < 40; ++k) {
      const Pose pose = s == 0 ? random_pose(rng, 1.0) : Pose(V(0, 0, 0.002 * k), Eigen::Quaterniond::Identity());
      ContactRequest req;
      req.eps = s == 0 ? 0.15 : 0.2;
      req.max_pairs = 20;  // also the cut after the closest 20
      ContactResult ra, rb;
      a->contacts(pose, req, ra);
      b->contacts(pose, req, rb);
      ASSERT_EQ(ra.pairs.size(), rb.pairs.size()) << s << "/" << k;
      EXPECT_EQ(ra.truncated, rb.truncated);
      for (std::size_t i = 0; i < ra.pairs.size(); ++i) {
        const ContactPair &p = ra.pairs[i], &q = rb.pairs[i];
        EXPECT_EQ(p.kind, q.kind) << s << "/" << k << "/" << i;
        for (std::size_t j = 0; j < 3; ++j) {
          EXPECT_EQ(shift(p.robot_feature[j]), q.robot_feature[j]) << s << "/" << k << "/" << i;
          EXPECT_EQ(shift(p.obstacle_feature[j]), q.obstacle_feature[j]) << s << "/" << k << "/" << i;
        }
        EXPECT_EQ(p.triangles.robot_triangle, q.triangles.robot_triangle);
        EXPECT_EQ(p.separation, q.separation);
        EXPECT_EQ(p.robot_point, q.robot_point);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 200u);
}

TEST(Proximity, ConcurrentQueriesMatchSequentialOnes) {
  std::mt19937_64 rng(21);
  Scene scene;
  scene.robot = random_soup(rng, 40, V::Zero(), 0.6, 0.4);
  scene.obstacles.push_back(random_soup(rng, 80, V::Zero(), 1.5, 0.5));
  const auto backend = make_collision_backend("cgal", scene);
  std::vector<Pose> poses;
  for (int i = 0; i < 64; ++i) poses.push_back(random_pose(rng, 2.0));
  auto run = [&](std::size_t begin, std::size_t step, std::vector<double>& d, std::vector<std::size_t>& n) {
    for (std::size_t i = begin; i < poses.size(); i += step) {
      DistanceResult r;
      backend->distance(poses[i], DistanceRequest{}, r);
      d[i] = r.distance;
      ContactRequest req;
      req.eps = 0.05;
      ContactResult c;
      backend->contacts(poses[i], req, c);
      n[i] = c.pairs.size();
    }
  };
  std::vector<double> d1(poses.size()), d2(poses.size());
  std::vector<std::size_t> n1(poses.size()), n2(poses.size());
  run(0, 1, d1, n1);
  std::thread a([&] { run(0, 2, d2, n2); });
  std::thread b([&] { run(1, 2, d2, n2); });
  a.join();
  b.join();
  EXPECT_EQ(d1, d2);
  EXPECT_EQ(n1, n2);
}

}  // namespace

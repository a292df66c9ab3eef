// The same clear-cut cases over both backends (TYPED_TEST), and the factory.
#include "geometry/cgal/cgal_backend.h"
#include "geometry/collision_backend.h"
#if RRRT_WITH_FCL
#endif
#include "geometry/input_error.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <regex>
#include <thread>

namespace {

using namespace rrrt::geometry;
using rrrt::test::box_mesh;
using rrrt::test::unit_box;
using V = Eigen::Vector3d;

struct CgalName {
  static constexpr const char* name = "cgal";
};
struct FclName {
  static constexpr const char* name = "fcl";
};
struct BulletName {
  static constexpr const char* name = "bullet";
};

// Every backend this build has.
const std::vector<std::string> kBackends = {"cgal"
#if RRRT_WITH_FCL
                                            ,
                                            "fcl"
#endif
#if RRRT_WITH_BULLET
                                            ,
                                            "bullet"
#endif
};

template <class Name>
class CollisionBackendTest : public ::testing::Test {
 protected:
  static std::unique_ptr<CollisionBackend> make(const Scene& scene) {
    return make_collision_backend(Name::name, scene);
  }
  static Scene box_scene() {
    Scene s;
    s.robot = box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
    s.obstacles.push_back(unit_box());
    return s;
  }
  static Pose at(double x, double y, double z) { return Pose(V(x, y, z), Eigen::Quaterniond::Identity()); }
};

#if RRRT_WITH_FCL && RRRT_WITH_BULLET
using BackendNames = ::testing::Types<CgalName, FclName, BulletName>;
#elif RRRT_WITH_FCL
using BackendNames = ::testing::Types<CgalName, FclName>;
#else
using BackendNames = ::testing::Types<CgalName>;
#endif
TYPED_TEST_SUITE(CollisionBackendTest, BackendNames);

TYPED_TEST(CollisionBackendTest, NameAndCapabilities) {
  auto b = this->make(this->box_scene());
  EXPECT_EQ(b->name(), TypeParam::name);
  const Capabilities caps = b->capabilities();
  EXPECT_EQ(caps.exact, b->name() == "cgal");
  EXPECT_EQ(caps.containment, b->name() == "cgal");  // FCL and Bullet test surfaces only
  EXPECT_EQ(caps.distance, b->name() != "bullet");   // GImpact reports overlapping pairs only
  if (!caps.distance) {
    DistanceResult d;
    EXPECT_THROW(b->distance(this->at(3, 0.5, 0.5), DistanceRequest{}, d), std::logic_error);
  }
}

TYPED_TEST(CollisionBackendTest, DisjointBoxesAreFree) {
  auto b = this->make(this->box_scene());
  CollisionResult r;
  b->collide(this->at(3, 0.5, 0.5), CollisionRequest{}, r);
  EXPECT_FALSE(r.in_collision);
  EXPECT_TRUE(r.pairs.empty());
  EXPECT_EQ(r.status, QueryStatus::Decided);
  EXPECT_FALSE(b->in_collision(this->at(0.5, 0.5, 2.5)));
  EXPECT_FALSE(b->in_collision(Pose(V(-1.2, -1.2, 0.5), Eigen::Quaterniond(Eigen::AngleAxisd(0.7, V(0, 0, 1))))));
}

TYPED_TEST(CollisionBackendTest, PenetratingBoxesCollideWithAWitness) {
  Scene scene = this->box_scene();
  auto b = this->make(scene);
  CollisionResult r;
  b->collide(this->at(1.2, 0.3, 0.4), CollisionRequest{}, r);
  ASSERT_TRUE(r.in_collision);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0].obstacle, 0);
  EXPECT_GE(r.pairs[0].obstacle_triangle, 0);
  EXPECT_LT(r.pairs[0].obstacle_triangle, 12);
  EXPECT_GE(r.pairs[0].robot_triangle, 0);
  EXPECT_LT(r.pairs[0].robot_triangle, 12);
  EXPECT_FALSE(r.by_containment);
  EXPECT_EQ(r.guarantee, b->capabilities().exact ? Guarantee::Exact : Guarantee::Approximate);
  // Rotated, still overlapping a corner.
  EXPECT_TRUE(
      b->in_collision(Pose(V(1.3, 1.3, 0.5), Eigen::Quaterniond(Eigen::AngleAxisd(0.6, V(1, 2, 3).normalized())))));
}

TYPED_TEST(CollisionBackendTest, WitnessNamesTheRightObstacle) {
  Scene scene = this->box_scene();
  scene.obstacles.insert(scene.obstacles.begin(), box_mesh(V(10, 10, 10), V(11, 11, 11)));
  scene.obstacles.push_back(TriangleMesh{});  // an empty obstacle is allowed
  auto b = this->make(scene);
  CollisionResult r;
  b->collide(this->at(1.2, 0.3, 0.4), CollisionRequest{}, r);
  ASSERT_TRUE(r.in_collision);
  EXPECT_EQ(r.pairs.at(0).obstacle, 1);
  b->collide(this->at(10.2, 10.3, 10.9), CollisionRequest{}, r);
  ASSERT_TRUE(r.in_collision);
  EXPECT_EQ(r.pairs.at(0).obstacle, 0);
}

TYPED_TEST(CollisionBackendTest, CollectsSeveralPairsOnRequest) {
  auto b = this->make(this->box_scene());
  CollisionRequest req;
  req.first_hit_only = false;
  req.max_pairs = 1000;
  CollisionResult r;
  b->collide(this->at(1.0, 0.45, 0.55), req, r);  // robot box straddles the face x = 1
  ASSERT_TRUE(r.in_collision);
  EXPECT_GT(r.pairs.size(), 4u);
  req.max_pairs = 3;
  b->collide(this->at(1.0, 0.45, 0.55), req, r);
  EXPECT_EQ(r.pairs.size(), 3u);
}

TYPED_TEST(CollisionBackendTest, NoObstaclesMeansFree) {
  Scene scene;
  scene.robot = unit_box();
  auto b = this->make(scene);
  EXPECT_FALSE(b->in_collision(Pose::identity()));
}

TYPED_TEST(CollisionBackendTest, FarOffCoordinatesClearCases) {
  const V off(1e6, -1e6, 1e6);
  Scene scene;
  scene.robot = box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  scene.obstacles.push_back(box_mesh(off, off + V(1, 1, 1)));
  auto b = this->make(scene);
  EXPECT_TRUE(b->in_collision(Pose(off + V(1.2, 0.5, 0.5), Eigen::Quaterniond::Identity())));
  EXPECT_FALSE(b->in_collision(Pose(off + V(1.6, 0.5, 0.5), Eigen::Quaterniond::Identity())));
}

TYPED_TEST(CollisionBackendTest, CountersCountQueries) {
  auto b = this->make(this->box_scene());
  b->reset_counters();
  for (int i = 0; i < 5; ++i) b->in_collision(this->at(0.2 * i, 0, 0));
  EXPECT_EQ(b->counters().collision_queries.load(), 5u);
  EXPECT_GT(b->counters().collision_ns.load(), 0u);
  b->reset_counters();
  EXPECT_EQ(b->counters().collision_queries.load(), 0u);
}

TYPED_TEST(CollisionBackendTest, BadPoseIsInputError) {
  auto b = this->make(this->box_scene());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(b->in_collision(Pose(V(nan, 0, 0), Eigen::Quaterniond::Identity())), rrrt::InputError);
  EXPECT_THROW(b->in_collision(Pose(V(0, 0, 0), Eigen::Quaterniond(0, 0, 0, 0))), rrrt::InputError);
  // A non-unit quaternion means its normalized rotation.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, V(0, 1, 0)));
  Eigen::Quaterniond q3 = q;
  q3.coeffs() *= 3.0;
  EXPECT_EQ(b->in_collision(Pose(V(1.35, 0.5, 0.5), q)), b->in_collision(Pose(V(1.35, 0.5, 0.5), q3)));
}

TYPED_TEST(CollisionBackendTest, ConcurrentQueriesMatchSerial) {
  Scene scene;
  scene.robot = rrrt::test::torus_mesh(1.0, 0.3, 24, 12);
  scene.obstacles.push_back(rrrt::test::torus_mesh(1.0, 0.3, 24, 12));
  scene.obstacles.push_back(box_mesh(V(-3, -3, -0.2), V(3, 3, -0.1)));
  auto b = this->make(scene);
  std::mt19937 rng(7);
  std::vector<Pose> poses;
  for (int i = 0; i < 400; ++i) poses.push_back(rrrt::test::random_pose(rng, -2.5, 2.5));
  std::vector<int> serial(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) serial[i] = b->in_collision(poses[i]);
  ASSERT_GT(std::count(serial.begin(), serial.end(), 1), 20);
  ASSERT_GT(std::count(serial.begin(), serial.end(), 0), 20);
  const int threads = 4;
  std::vector<std::vector<int>> got(threads, std::vector<int>(poses.size()));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int rep = 0; rep < 3; ++rep)
        for (std::size_t i = 0; i < poses.size(); ++i) {
          // Each thread walks the poses in its own order (a rotation, reversed for odd threads).
          const std::size_t j = (i + 97 * static_cast<std::size_t>(t)) % poses.size();
          const std::size_t k = t % 2 ? poses.size() - 1 - j : j;
          got[static_cast<std::size_t>(t)][k] = b->in_collision(poses[k]);
        }
    });
  for (auto& th : pool) th.join();
  for (int t = 0; t < threads; ++t) EXPECT_EQ(got[static_cast<std::size_t>(t)], serial) << "thread " << t;
  EXPECT_EQ(b->counters().collision_queries.load(), poses.size() * (1 + 3 * threads));
}

// ---- factory ----

TEST(CollisionBackendFactory, KnowsItsNames) {
  EXPECT_EQ(collision_backend_names(), kBackends);
  Scene scene;
  scene.robot = unit_box();
  for (const auto& name : collision_backend_names()) EXPECT_EQ(make_collision_backend(name, scene)->name(), name);
}

TEST(CollisionBackendFactory, UnknownNameListsTheKnownOnes) {
  Scene scene;
  scene.robot = unit_box();
  try {
    make_collision_backend("ode", scene);
    FAIL() << "expected InputError";
  } catch (const rrrt::InputError& e) {
    std::string known = "cgal";
    for (std::size_t k = 1; k < kBackends.size(); ++k) known += ", " + kBackends[k];
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("unknown collision backend 'ode'.*" + known))) << e.what();
  }
}

TEST(CollisionBackendFactory, RejectsBadScenes) {
  for (const std::string& name : kBackends) {
    Scene empty_robot;
    empty_robot.obstacles.push_back(unit_box());
    try {
      make_collision_backend(name, empty_robot);
      FAIL() << "expected InputError";
    } catch (const rrrt::InputError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex("robot mesh.*no triangles"))) << e.what();
    }
    Scene bad_index;
    bad_index.robot = unit_box();
    bad_index.obstacles.push_back(unit_box());
    bad_index.obstacles[0].name = "walls.obj";
    bad_index.obstacles[0].triangles[3][1] = 8;
    try {
      make_collision_backend(name, bad_index);
      FAIL() << "expected InputError";
    } catch (const rrrt::InputError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex("obstacle 0 mesh 'walls.obj': triangle 3 has vertex index 8")))
          << e.what();
    }
    Scene nan_vertex;
    nan_vertex.robot = unit_box();
    nan_vertex.robot.vertices[5].y() = std::numeric_limits<double>::infinity();
    try {
      make_collision_backend(name, nan_vertex);
      FAIL() << "expected InputError";
    } catch (const rrrt::InputError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex("vertex 5 has a non-finite coordinate"))) << e.what();
    }
  }
}

}  // namespace

// Certification on the exact backend, with motions built to fool a fast
// certifier: a sliver crossed between two free configurations, a contact of
// exactly zero distance at one interior parameter, and rotations whose
// farthest robot point moves most.
#include "planning/certification/motion_certifier.h"
#include "planning/certification/background_certifier.h"
#include "planning/space/interpolation.h"

#include "geometry/collision_backend.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <thread>

namespace {

using namespace rrrt::planning;
using rrrt::geometry::Bounds3;
using rrrt::geometry::Pose;
using rrrt::geometry::Scene;
using rrrt::test::box_mesh;
using rrrt::test::triangle_mesh;
using V = Eigen::Vector3d;

struct CertifierRig {
  Scene scene;
  std::unique_ptr<rrrt::geometry::CollisionBackend> backend;
  std::unique_ptr<Se3Space> space;
  std::unique_ptr<MotionCertifier> certifier;

  explicit CertifierRig(Scene s) : scene(std::move(s)) {
    backend = rrrt::geometry::make_collision_backend("cgal", scene);
    Bounds3 bounds;
    bounds.min = V(-20, -20, -20);
    bounds.max = V(20, 20, 20);
    space = std::make_unique<Se3Space>(
        bounds, std::make_shared<const rrrt::geometry::DispMetric>(rrrt::geometry::DispMetric(scene.robot)));
    certifier = std::make_unique<MotionCertifier>(*space, *backend, CertifierSettings{});
  }
  bool free_at(const Pose& a, const Pose& b, double s) const { return !backend->in_collision(interpolate(a, b, s)); }
};

// A rod along x from -5 to 5, 0.2 thick, as ten unit boxes (triangles of
// a realistic size: not one triangle spanning the whole rod).
rrrt::geometry::TriangleMesh rod() {
  rrrt::geometry::TriangleMesh m;
  for (int k = -5; k < 5; ++k) {
    const auto piece = box_mesh(V(k, -0.1, -0.1), V(k + 1, 0.1, 0.1));
    const int base = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), piece.vertices.begin(), piece.vertices.end());
    for (auto t : piece.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return m;
}

Pose at(double x, double y = 0, double z = 0) { return Pose(V(x, y, z), Eigen::Quaterniond::Identity()); }
Pose turned(double angle) { return Pose(V::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(angle, V::UnitZ()))); }

TEST(MotionCertifier, SliverCrossedBetweenFreeConfigurationsIsACollision) {
  // A needle triangle 1e-6 high standing in the plane x = 0; the cube passes
  // through it. Samples one unit apart at x = -0.5 and 0.5 are both free.
  Scene scene;
  scene.robot = box_mesh(V(-0.1, -0.1, -0.1), V(0.1, 0.1, 0.1));
  scene.obstacles.push_back(triangle_mesh(V(0, -2, 0), V(0, 2, 0), V(0, 0, 1e-6)));
  const CertifierRig t(scene);
  const Pose a = at(-5.5), b = at(4.5);
  for (int k = 0; k <= 10; ++k) EXPECT_TRUE(t.free_at(a, b, k / 10.0)) << k;
  const Certification c = t.certifier->certify(a, b);
  EXPECT_EQ(c.outcome, CertificationOutcome::Collision) << c.reason;
  EXPECT_FALSE(t.free_at(a, b, c.s));
}

TEST(MotionCertifier, ZeroDistanceAtOneInteriorParameterIsNeverCertified) {
  // The robot's lower edge and the obstacle's upper edge are parallel (along
  // y) at height 0: they meet exactly when the robot's x is 0, and are apart
  // by |x| otherwise.
  Scene scene;
  scene.robot = triangle_mesh(V(0, -1, 0), V(0, 1, 0), V(0, 0, 1));
  scene.obstacles.push_back(triangle_mesh(V(0, -1, 0), V(0, 1, 0), V(0, 0, -1)));
  const CertifierRig t(scene);
  // x = 0 at s = 1/3, which no double parameter hits exactly...
  const Certification c = t.certifier->certify(at(-1), at(2));
  EXPECT_NE(c.outcome, CertificationOutcome::Certified) << "the motion touches at s = 1/3";
  EXPECT_NEAR(c.s, 1.0 / 3, 1e-6) << c.reason;
  // ...and at s = 1/2, which the first window's midpoint is.
  const Certification half = t.certifier->certify(at(-1), at(1));
  EXPECT_EQ(half.outcome, CertificationOutcome::Collision) << half.reason;
  EXPECT_EQ(half.s, 0.5);
  // Shifted up by 1e-3, it is free all along and certifies.
  const Certification above = t.certifier->certify(at(-1, 0, 1e-3), at(2, 0, 1e-3));
  EXPECT_EQ(above.outcome, CertificationOutcome::Certified) << above.reason;
}

TEST(MotionCertifier, RotationSweepingTheFarEndIntoAnObstacleIsACollision) {
  // A rod 10 long turns a quarter turn about z; a small block at radius 4.8,
  // 40 degrees round, is in the sweep of its far end only.
  Scene scene;
  scene.robot = rod();
  const double angle = 40 * M_PI / 180;
  const V centre(4.8 * std::cos(angle), 4.8 * std::sin(angle), 0);
  scene.obstacles.push_back(box_mesh(centre - V(0.02, 0.02, 0.02), centre + V(0.02, 0.02, 0.02)));
  const CertifierRig t(scene);
  const Pose a = turned(0), b = turned(M_PI / 2);
  for (int k = 0; k <= 8; ++k) EXPECT_TRUE(t.free_at(a, b, k / 8.0)) << k;  // a discrete check at 11.25 degrees
  const Certification c = t.certifier->certify(a, b);
  EXPECT_EQ(c.outcome, CertificationOutcome::Collision) << c.reason;
  EXPECT_FALSE(t.free_at(a, b, c.s));
  EXPECT_NEAR(c.s, 40.0 / 90, 0.02);
}

TEST(MotionCertifier, RotationPassingCloseToTheAxisCertifiesInFewQueries) {
  // The same quarter turn with a block 0.05 above the rod near the axis and
  // one just beyond the far end's reach (radius 5.2 > 5.002).
  Scene scene;
  scene.robot = rod();
  scene.obstacles.push_back(box_mesh(V(-0.3, -0.3, 0.15), V(0.3, 0.3, 0.5)));
  const double angle = 40 * M_PI / 180;
  const V far(5.2 * std::cos(angle), 5.2 * std::sin(angle), 0);
  scene.obstacles.push_back(box_mesh(far, far + V(0.3, 0.3, 0.1)));
  const CertifierRig t(scene);
  const Certification c = t.certifier->certify(turned(0), turned(M_PI / 2));
  EXPECT_EQ(c.outcome, CertificationOutcome::Certified) << c.reason;
  // A bound by the farthest point alone (7.9 of motion against a 0.05 gap)
  // would need more than 150 windows; per-point bounds need far fewer.
  EXPECT_LT(c.steps, 150u);
}

TEST(MotionCertifier, SlidingCloseAlongAFloorCertifiesInFewQueries) {
  // 1e-4 above the floor for 10 units: a bound by the distance alone needs
  // 10 / 2e-4 = 50,000 windows; the floor's plane takes it in a few.
  Scene scene;
  scene.robot = box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  scene.obstacles.push_back(box_mesh(V(-10, -10, -1), V(10, 10, -0.5001)));
  const CertifierRig t(scene);
  const Certification c = t.certifier->certify(at(-5), at(5));
  EXPECT_EQ(c.outcome, CertificationOutcome::Certified) << c.reason;
  EXPECT_LT(c.steps, 40u);
  // Tilting on the way (a rotation of 1e-3 rad moves the corners 7e-4 > 1e-4) collides.
  const Pose tilted(V(5, 0, 0), Eigen::Quaterniond(Eigen::AngleAxisd(1e-3, V::UnitY())));
  const Certification t2 = t.certifier->certify(at(-5), tilted);
  EXPECT_EQ(t2.outcome, CertificationOutcome::Collision) << t2.reason;
}

TEST(MotionCertifier, InOrderOnTwoThreadsMatchesOneThread) {
  Scene scene;
  scene.robot = box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  scene.obstacles.push_back(box_mesh(V(-1, 2, -1), V(10, 3, 1)));
  const CertifierRig t(scene);
  std::vector<std::pair<Pose, Pose>> motions;
  for (int k = 0; k < 6; ++k) motions.emplace_back(at(k, 0), at(k + 1, 1.4));  // clearance 0.1 at the end
  motions.emplace_back(at(6, 1.4), at(6, 2.4));                                // into the block
  motions.emplace_back(at(7, 0), at(8, 0));
  const auto one = t.certifier->certify_in_order(motions, 1);
  const auto two = t.certifier->certify_in_order(motions, 2);
  ASSERT_EQ(one.size(), 7u) << "answers end at the first failure";
  ASSERT_EQ(two.size(), one.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].outcome, two[i].outcome) << i;
    EXPECT_EQ(one[i].s, two[i].s) << i;
    EXPECT_EQ(one[i].steps, two[i].steps) << i;
  }
  for (std::size_t i = 0; i + 1 < one.size(); ++i) EXPECT_EQ(one[i].outcome, CertificationOutcome::Certified) << i;
  EXPECT_EQ(one.back().outcome, CertificationOutcome::Collision);
}

// The answer for `key`, waiting for the worker without taking the motion
// over (a deadline only against a hang: nothing here depends on speed).
std::optional<Certification> wait_for(BackgroundCertifier& background, std::uint64_t key) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!background.has_answer(key) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return background.take(key);
}

TEST(BackgroundCertifier, AnswersAsTheCertifierDoesOnlyWhileResumed) {
  Scene scene;
  scene.robot = box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  scene.obstacles.push_back(box_mesh(V(-1, 2, -1), V(10, 3, 1)));
  const CertifierRig t(scene);
  const std::vector<std::pair<Pose, Pose>> motions = {
      {at(0, 0), at(1, 1.4)}, {at(6, 1.4), at(6, 2.4)}, {at(7, 0), at(8, 0)}, {at(0, 0), at(0, 1.49)}};
  BackgroundCertifier background(*t.certifier);
  for (std::uint64_t k = 0; k < motions.size(); ++k) background.submit(k, motions[k].first, motions[k].second);
  // Paused from the start: nothing is certified.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(background.busy_seconds(), 0.0);
  EXPECT_EQ(background.backlog(), motions.size());
  // A motion taken over before its answer is dropped, never answered.
  EXPECT_FALSE(background.take(3).has_value());
  background.resume();
  for (std::uint64_t k = 0; k < 3; ++k) {
    const std::optional<Certification> c = wait_for(background, k);
    ASSERT_TRUE(c.has_value()) << k;
    const Certification direct = t.certifier->certify(motions[k].first, motions[k].second);
    EXPECT_EQ(c->outcome, direct.outcome) << k;
    EXPECT_EQ(c->s, direct.s) << k;
    EXPECT_EQ(c->steps, direct.steps) << k;
    EXPECT_EQ(c->clearance_tests, direct.clearance_tests) << k;
    EXPECT_FALSE(background.take(k).has_value()) << "an answer is handed over once";
  }
  EXPECT_EQ(t.certifier->certify(motions[1].first, motions[1].second).outcome, CertificationOutcome::Collision);
  EXPECT_FALSE(background.take(3).has_value());
  EXPECT_GT(background.busy_seconds(), 0.0);
  // Paused again: a new motion waits for resume().
  background.pause();
  const double busy = background.busy_seconds();
  background.submit(10, at(0, 0), at(2, 0));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(background.busy_seconds(), busy);
  EXPECT_GE(background.backlog(), 1u);
  background.resume();
  const std::optional<Certification> late = wait_for(background, 10);
  ASSERT_TRUE(late.has_value());
  EXPECT_EQ(late->outcome, CertificationOutcome::Certified);
  EXPECT_EQ(background.backlog(), 0u);  // the claimed motion 3 was dropped before it (FIFO)
}

TEST(BackgroundCertifier, PauseAndClearWhileBusyLeaveNoWrongAnswer) {
  // A rod's quarter turn under a block 0.05 above it (9 windows, 10 us),
  // 2,000 times over: pause() and clear() meet the worker busy.
  Scene scene;
  scene.robot = rod();
  scene.obstacles.push_back(box_mesh(V(-0.3, -0.3, 0.15), V(0.3, 0.3, 0.5)));
  const CertifierRig t(scene);
  const Pose a = turned(0), b = turned(M_PI / 2);
  const Certification direct = t.certifier->certify(a, b);
  ASSERT_EQ(direct.outcome, CertificationOutcome::Certified) << direct.reason;
  ASSERT_GT(direct.steps, 5u);
  constexpr std::uint64_t kMotions = 2000;
  BackgroundCertifier background(*t.certifier);
  // Interrupted by pause() and queued again (or finished first): the same
  // answers either way.
  for (std::uint64_t k = 0; k < kMotions; ++k) background.submit(k, a, b);
  background.resume();
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  background.pause();
  background.resume();
  for (std::uint64_t k = 0; k < kMotions; ++k) {
    const std::optional<Certification> c = wait_for(background, k);
    ASSERT_TRUE(c.has_value()) << k;
    EXPECT_EQ(c->outcome, direct.outcome) << k;
    EXPECT_EQ(c->steps, direct.steps) << k;
    EXPECT_EQ(c->clearance_tests, direct.clearance_tests) << k;
  }
  // Cleared while busy, then every key reused for a motion into the block:
  // the answers are the new motions', never a dropped one's.
  for (std::uint64_t k = 0; k < kMotions; ++k) background.submit(k, a, b);
  background.resume();
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  background.pause();
  background.clear();
  for (std::uint64_t k = 0; k < kMotions; ++k) background.submit(k, at(0, 0, 0), at(0, 0, 0.2));
  background.resume();
  for (std::uint64_t k = 0; k < kMotions; ++k) {
    const std::optional<Certification> c = wait_for(background, k);
    ASSERT_TRUE(c.has_value()) << k;
    EXPECT_EQ(c->outcome, CertificationOutcome::Collision) << k;
  }
}

#if RRRT_WITH_FCL
TEST(MotionCertifier, FclCannotCertify) {
  Scene scene;
  scene.robot = box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  scene.obstacles.push_back(box_mesh(V(5, 5, 5), V(6, 6, 6)));
  const auto fcl = rrrt::geometry::make_collision_backend("fcl", scene);
  const CertifierRig t(scene);
  const MotionCertifier certifier(*t.space, *fcl, CertifierSettings{});
  const Certification c = certifier.certify(at(0), at(1));
  EXPECT_EQ(c.outcome, CertificationOutcome::NotCertified);
  EXPECT_TRUE(c.unsupported);
}
#endif

}  // namespace

// The exact backend's certification query ("does the robot stay clear of
// every obstacle during the window's motion?") against exact ground truth.
#include "geometry/collision_backend.h"
#include "geometry/exact_reference.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using namespace rrrt::geometry;
using V = Eigen::Vector3d;

Scene random_scene(std::mt19937& rng) {
  Scene scene;
  scene.robot = rrrt::test::random_soup(rng, 20, 1.0);
  for (auto& v : scene.robot.vertices) v -= V(0.5, 0.5, 0.5);  // body origin inside the robot
  scene.obstacles.push_back(rrrt::test::random_soup(rng, 40, 6.0));
  return scene;
}

ClearanceResult clearance(const CollisionBackend& backend, const Pose& pose, double translation, double angular = 0,
                          const V& axis = V::UnitZ(), const V& sweep = V::Zero()) {
  ClearanceRequest request;
  request.translation = translation;
  request.angular = angular;
  request.axis = axis;
  request.sweep = sweep;
  ClearanceResult result;
  backend.clearance(pose, request, result);
  return result;
}

TEST(Clearance, AgreesWithTheExactDistanceOnRandomSoups) {
  std::mt19937 rng(5);
  int clear_cases = 0, short_cases = 0, colliding = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Scene scene = random_scene(rng);
    const auto backend = make_collision_backend("cgal", scene);
    ASSERT_TRUE(backend->capabilities().clearance);
    for (int k = 0; k < 15; ++k) {
      const Pose pose = rrrt::test::random_pose(rng, 0.0, 6.0);
      const ExactReference truth = exact_reference(scene, pose, /*containment=*/false);
      // Zero clearance asks "are the surfaces apart?": exactly the collision answer.
      const ClearanceResult zero = clearance(*backend, pose, 0);
      EXPECT_EQ(zero.clear, !truth.in_collision) << trial << "/" << k;
      EXPECT_EQ(zero.in_collision, truth.in_collision) << trial << "/" << k;
      if (truth.in_collision) {
        ++colliding;
        EXPECT_FALSE(clearance(*backend, pose, 1e-3).clear);
        continue;
      }
      const double d = std::sqrt(truth.squared_distance);
      for (const double f : {0.25, 0.99, 1.01, 3.0}) {
        const ClearanceResult r = clearance(*backend, pose, f * d);
        EXPECT_EQ(r.clear, f < 1) << trial << "/" << k << " r = " << f << " d";
        EXPECT_FALSE(r.in_collision);
        if (r.clear) {
          ++clear_cases;
          EXPECT_GE(r.reach, 1.0);
          EXPECT_LE(r.reach * f * d, d * (1 + 1e-9)) << "the reach never claims more than the distance";
        } else {
          ++short_cases;
          EXPECT_LT(r.pair_distance, f * d * (1 + 1e-8));
          EXPECT_GE(r.pair_distance, d * (1 - 1e-9));
        }
      }
    }
  }
  EXPECT_GT(clear_cases, 40);
  EXPECT_GT(short_cases, 40);
  EXPECT_GT(colliding, 10);
}

// The window's motion (ClearanceRequest): rotation by u angular about the
// body axis and translation by u sweep, u in [-1, 1].
Pose window_pose(const Pose& centre, double u, double angular, const V& axis, const V& sweep) {
  Pose q = centre;
  q.rotation = centre.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(u * angular, axis));
  q.translation = centre.translation + u * sweep;
  return q;
}

// The exact collision query (checked against exact_reference by its own
// tests) at `samples` + 1 poses of the window scaled by `scale`.
bool window_collides(const CollisionBackend& exact, const Pose& centre, double scale, double angular, const V& axis,
                     const V& sweep, int samples) {
  for (int i = 0; i <= samples; ++i) {
    const double u = scale * (2.0 * i / samples - 1);
    CollisionResult r;
    exact.collide(window_pose(centre, u, angular, axis, sweep), CollisionRequest{}, r);
    if (r.in_collision) return true;
  }
  return false;
}

// A window's query with only the rounding allowance beside its motion.
ClearanceResult window_clearance(const CollisionBackend& backend, const Pose& pose, double angular, const V& axis,
                                 const V& sweep) {
  return clearance(backend, pose, 1e-12, angular, axis, sweep);
}

// Random soups (`scenes` of them) and `poses` random poses in each: calls
// visit(backend, pose, axis, scene index, pose index) for the poses that are
// free (exact reference), with a random unit axis.
template <class Visit>
void for_free_random_poses(std::mt19937& rng, int scenes, int poses, Visit&& visit) {
  for (int trial = 0; trial < scenes; ++trial) {
    const Scene scene = random_scene(rng);
    const auto backend = make_collision_backend("cgal", scene);
    for (int k = 0; k < poses; ++k) {
      const Pose pose = rrrt::test::random_pose(rng, 0.0, 6.0);
      if (exact_reference(scene, pose, false).in_collision) continue;
      const V axis = rrrt::test::random_pose(rng, 0, 0).rotation * V::UnitX();
      visit(*backend, pose, axis, trial, k);
    }
  }
}

TEST(Clearance, ClearAnswersKeepTheWholeWindowFreeUpToTheirReach) {
  // Random windows (rotation and translation together): wherever the answer
  // is clear, no sampled configuration of the window, scaled by its reach
  // (capped at 4), collides; and where a sample of the window collides, the
  // answer is never clear.
  std::mt19937 rng(9);
  int clear_cases = 0, colliding_windows = 0;
  std::uniform_real_distribution<double> unit(-1, 1);
  for_free_random_poses(
      rng, 6, 20, [&](const CollisionBackend& exact, const Pose& pose, const V& axis, int trial, int k) {
        const CollisionBackend* backend = &exact;
        const V sweep = 0.3 * V(unit(rng), unit(rng), unit(rng));
        const double angular = 0.3;
        const ClearanceResult r = window_clearance(*backend, pose, angular, axis, sweep);
        if (r.clear) {
          ++clear_cases;
          EXPECT_GE(r.reach, 1.0);
          EXPECT_FALSE(window_collides(*backend, pose, std::min(r.reach, 4.0), angular, axis, sweep, 60))
              << trial << "/" << k << " reach " << r.reach;
        } else if (window_collides(*backend, pose, 1.0, angular, axis, sweep, 60)) {
          ++colliding_windows;
        }
      });
  EXPECT_GT(clear_cases, 10);
  EXPECT_GT(colliding_windows, 5);
}

TEST(Clearance, WindowsOfOneMotionCarryTheirFrontSoundly) {
  // Motions pose(s) = start turned by s theta about an axis and moved by s T,
  // covered left to right by windows sharing one front (pairs proven apart
  // beyond a window are carried untested into the next): every clear
  // answer's `until` is collision-free when sampled, and the walk ends at a
  // colliding sample whenever it stops short.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(-1, 1);
  int motions = 0, carried_windows = 0;
  for_free_random_poses(
      rng, 8, 15, [&](const CollisionBackend& exact, const Pose& start, const V& axis, int trial, int k) {
        const CollisionBackend* backend = &exact;
        const V travel = 2.0 * V(unit(rng), unit(rng), unit(rng));
        const double theta = 1.0;
        auto at = [&](double s) { return window_pose(start, s, theta, axis, travel); };
        ClearanceFront front;
        double s = 0, width = 0.02;
        int windows = 0;
        bool stalled = false;
        while (s < 1 && windows < 400) {
          const double h = 0.5 * width, m = s + h;
          ClearanceRequest request;
          request.front = &front;
          request.translation = 1e-12;
          request.sweep = h * travel;
          request.angular = h * theta;
          request.axis = axis;
          request.window_centre = m;
          request.window_half = h;
          ClearanceResult r;
          backend->clearance(at(m), request, r);
          ++windows;
          if (!r.clear) {
            width *= 0.5;
            if (width < 1e-5) {
              stalled = true;
              break;
            }
            continue;
          }
          ASSERT_GE(r.until, m + h);
          const double until = std::min(r.until, 1.0);
          for (int i = 0; i <= 40; ++i) {
            const double si = s + (until - s) * i / 40;
            CollisionResult c;
            backend->collide(at(si), CollisionRequest{}, c);
            ASSERT_FALSE(c.in_collision) << trial << "/" << k << " s " << si << " in [" << s << ", " << until << "]";
          }
          if (until > m + h) ++carried_windows;
          width = until - s;
          s = until;
        }
        if (stalled) {
          // Stopped against an obstacle: the motion does meet one shortly after.
          bool hit = false;
          for (int i = 1; i <= 200 && !hit; ++i) {
            CollisionResult c;
            backend->collide(at(std::min(1.0, s + 0.05 * i / 200)), CollisionRequest{}, c);
            hit = c.in_collision;
          }
          EXPECT_TRUE(hit) << trial << "/" << k << " stalled at " << s;
        }
        ++motions;
      });
  EXPECT_GT(motions, 20);
  EXPECT_GT(carried_windows, 20);
}

TEST(Clearance, AWindowThatFallsShortLeavesItsCutForTheNext) {
  // A small cube in the hole of a finely meshed torus, about 0.1 from its
  // inner wall, the motion taking it 0.35 toward the wall: its first half as
  // one window falls short (its centre is about 0.01 from the wall, its
  // half-motion 0.09), its first quarter is just clear (0.055 against
  // 0.044). The short walk leaves a cut: the pairs it proved apart over its
  // window (the tube's far side), which the quarter carries untested, and
  // the rest, which it tests again. The same answer as from the roots, and
  // its proven span is free. (Whether starting there saves tests depends on
  // the geometry: on the benchmark paths it saves 12-25% of them.)
  Scene scene;
  scene.robot = rrrt::test::box_mesh(V(-0.1, -0.1, -0.1), V(0.1, 0.1, 0.1));
  scene.obstacles.push_back(rrrt::test::torus_mesh(3, 1, 96, 48));
  const auto backend = make_collision_backend("cgal", scene);
  Pose start;
  start.translation = V(1.8, 0, 0);
  const V travel(0.35, 0, 0);
  auto at = [&](double s) {
    Pose q = start;
    q.translation += s * travel;
    return q;
  };
  auto window = [&](ClearanceFront& front, double lo, double hi) {
    const double h = 0.5 * (hi - lo), m = lo + h;
    ClearanceRequest request;
    request.front = &front;
    request.translation = 1e-12;
    request.sweep = h * travel;
    request.window_centre = m;
    request.window_half = h;
    ClearanceResult r;
    backend->clearance(at(m), request, r);
    return r;
  };
  ClearanceFront shared;
  const ClearanceResult half = window(shared, 0, 0.5);
  EXPECT_FALSE(half.clear);
  EXPECT_FALSE(half.in_collision);
  const std::size_t cut = shared.pairs.size();
  std::size_t proven = 0;
  for (const ClearanceFront::Entry& e : shared.pairs) proven += e.from <= 0 && e.until >= 0.5;
  EXPECT_GT(proven, 0u) << "the short walk's cut is kept, with what it proved";
  EXPECT_LT(proven, cut);
  const ClearanceResult after_short = window(shared, 0, 0.25);
  ClearanceFront fresh;
  const ClearanceResult from_roots = window(fresh, 0, 0.25);
  ASSERT_TRUE(after_short.clear);
  ASSERT_TRUE(from_roots.clear);
  for (int i = 0; i <= 50; ++i) {
    CollisionResult c;
    backend->collide(at(after_short.until * i / 50), CollisionRequest{}, c);
    EXPECT_FALSE(c.in_collision) << i;
  }
}

TEST(Clearance, RequirementGrowsWithTheDistanceFromTheAxis) {
  // A rod along x, 10 long; a block 0.3 beside its tip (+y), which a turn
  // about z sweeps toward it by 5 per radian.
  Scene scene;
  scene.robot = rrrt::test::box_mesh(V(-5, -0.05, -0.05), V(5, 0.05, 0.05));
  scene.obstacles.push_back(rrrt::test::box_mesh(V(4.5, 0.35, -0.5), V(5.5, 1, 0.5)));
  const auto backend = make_collision_backend("cgal", scene);
  // 0.05 rad moves the tip's corner to y = 0.30 < 0.35; 0.07 rad to 0.40.
  EXPECT_TRUE(clearance(*backend, Pose(), 0, 0.05, V::UnitZ()).clear);
  EXPECT_FALSE(clearance(*backend, Pose(), 0, 0.07, V::UnitZ()).clear);
  EXPECT_TRUE(window_collides(*backend, Pose(), 1.0, 0.07, V::UnitZ(), V::Zero(), 100));
  // About the x axis the rod's points stay within 0.071 of the axis.
  EXPECT_TRUE(clearance(*backend, Pose(), 0, 3.0, V::UnitX()).clear);
}

TEST(Clearance, ATurnThatMovesPointsTangentiallyCostsOnlyItsHigherOrders) {
  // The same rod with the block 0.3 above its tip (+z): a turn about z moves
  // the rod within its own plane, never toward the block. The isotropic
  // bound (0.07 rad x 5 = 0.35 > 0.3) would refuse it; a tangential turn
  // costs only its higher orders. (Far larger turns are refused: the
  // separating planes tried are those of the closest points, and a pair of
  // the rod's long side triangles with the block's side faces has them
  // diagonal.)
  Scene scene;
  scene.robot = rrrt::test::box_mesh(V(-5, -0.05, -0.05), V(5, 0.05, 0.05));
  scene.obstacles.push_back(rrrt::test::box_mesh(V(4.5, -0.5, 0.35), V(5.5, 0.5, 1)));
  const auto backend = make_collision_backend("cgal", scene);
  for (const double angular : {0.07, 0.1}) {
    EXPECT_TRUE(clearance(*backend, Pose(), 0, angular, V::UnitZ()).clear) << angular;
    EXPECT_FALSE(window_collides(*backend, Pose(), 1.0, angular, V::UnitZ(), V::Zero(), 100)) << angular;
  }
  // A turn about y tilts the tip up toward the block: 0.05 rad lifts its
  // corner by 0.25 (clear of 0.3), 0.08 rad by 0.40 (collides).
  EXPECT_TRUE(clearance(*backend, Pose(), 0, 0.05, V::UnitY()).clear);
  EXPECT_FALSE(clearance(*backend, Pose(), 0, 0.08, V::UnitY()).clear);
  EXPECT_TRUE(window_collides(*backend, Pose(), 1.0, 0.08, V::UnitY(), V::Zero(), 100));
}

TEST(Clearance, ABoxTurningAboutAnAxisAcrossItsLengthIsBoundByItsOwnExtents) {
  // The rod along x, 10 long and 0.1 thick, its tip 0.02 short of a block
  // beyond it (+x). A turn about z moves the tip sideways (+-y), toward the
  // block only by the rod's half-thickness times the angle and by the
  // turn's second order: at the root box pair the per-axis bound sees that
  // (the rod's box is long along x, thin along y), where a bound by the
  // box's radius (5 x the angle, 0.25 here) would have to descend to the
  // triangles. Clear, decided by that one pair, and no sample collides.
  Scene scene;
  scene.robot = rrrt::test::box_mesh(V(-5, -0.05, -0.05), V(5, 0.05, 0.05));
  scene.obstacles.push_back(rrrt::test::box_mesh(V(5.02, -1, -1), V(6, 1, 1)));
  const auto backend = make_collision_backend("cgal", scene);
  const double turn = 0.05;
  const ClearanceResult r = window_clearance(*backend, Pose(), turn, V::UnitZ(), V::Zero());
  ASSERT_TRUE(r.clear);
  EXPECT_GE(r.reach, 1.0);
  EXPECT_EQ(r.tests, 1u) << "the root pair is proven apart";
  EXPECT_FALSE(window_collides(*backend, Pose(), std::min(r.reach, 4.0), turn, V::UnitZ(), V::Zero(), 200));
  // Moving the rod 0.03 toward the block over the same window is too much.
  const ClearanceResult toward = window_clearance(*backend, Pose(), turn, V::UnitZ(), V(0.03, 0, 0));
  EXPECT_FALSE(toward.clear);
  EXPECT_TRUE(window_collides(*backend, Pose(), 1.0, turn, V::UnitZ(), V(0.03, 0, 0), 200));
}

TEST(Clearance, TranslationAndRotationOfOneWindowAreBoundTogether) {
  // A small block on an arm of 5 (body origin at 0), an obstacle 0.1 beside
  // it (+y). A turn of 0.05 rad about z moves it by 0.25 toward the
  // obstacle; a translation by -0.25 y over the same window undoes it (it
  // then moves by second-order amounts only): clear, and no sampled
  // configuration collides. The same translation the other way adds to the
  // turn: not clear, and the window does collide.
  Scene scene;
  scene.robot = rrrt::test::box_mesh(V(4.8, -0.05, -0.05), V(5, 0.05, 0.05));
  scene.obstacles.push_back(rrrt::test::box_mesh(V(4.5, 0.15, -0.5), V(5.5, 1, 0.5)));
  const auto backend = make_collision_backend("cgal", scene);
  const double turn = 0.05;
  const V undo(0, -5 * turn, 0);
  const ClearanceResult cancelled = window_clearance(*backend, Pose(), turn, V::UnitZ(), undo);
  EXPECT_TRUE(cancelled.clear);
  EXPECT_FALSE(window_collides(*backend, Pose(), std::min(cancelled.reach, 4.0), turn, V::UnitZ(), undo, 200));
  // Each alone is too much: 0.25 > 0.1.
  EXPECT_FALSE(window_clearance(*backend, Pose(), turn, V::UnitZ(), V::Zero()).clear);
  EXPECT_FALSE(window_clearance(*backend, Pose(), 0, V::UnitZ(), undo).clear);
  const ClearanceResult added = window_clearance(*backend, Pose(), turn, V::UnitZ(), -undo);
  EXPECT_FALSE(added.clear);
  EXPECT_FALSE(added.in_collision);
  EXPECT_TRUE(window_collides(*backend, Pose(), 1.0, turn, V::UnitZ(), -undo, 200));
}

TEST(Clearance, SlidingAlongAFaceIsClearByTheSeparatingPlane) {
  // A unit cube 1e-3 above a large floor: a translation of 5 along the floor
  // keeps it clear (no motion along the floor's normal), 2e-3 toward it does not.
  Scene scene;
  scene.robot = rrrt::test::box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
  scene.obstacles.push_back(rrrt::test::box_mesh(V(-50, -50, -1), V(50, 50, -0.501)));
  const auto backend = make_collision_backend("cgal", scene);
  auto sweeping = [&](const V& sweep) {
    ClearanceRequest request;
    request.translation = 1e-12;
    request.sweep = sweep;
    ClearanceResult r;
    backend->clearance(Pose(), request, r);
    return r;
  };
  const ClearanceResult along = sweeping(V(5, 3, 0));
  EXPECT_TRUE(along.clear);
  EXPECT_GE(along.reach, 1.0);
  EXPECT_TRUE(sweeping(V(0, 0, 0.9e-3)).clear);
  const ClearanceResult toward = sweeping(V(0, 0, 1.1e-3));
  EXPECT_FALSE(toward.clear);
  EXPECT_FALSE(toward.in_collision);
  EXPECT_NEAR(toward.pair_distance, 1e-3, 1e-12);
}

#if RRRT_WITH_FCL
TEST(Clearance, FclHasNoClearanceQuery) {
  Scene scene;
  scene.robot = rrrt::test::unit_box();
  scene.obstacles.push_back(rrrt::test::box_mesh(V(3, 3, 3), V(4, 4, 4)));
  const auto fcl = make_collision_backend("fcl", scene);
  EXPECT_FALSE(fcl->capabilities().clearance);
  ClearanceResult r;
  EXPECT_THROW(fcl->clearance(Pose(), ClearanceRequest{}, r), std::logic_error);
}
#endif

}  // namespace

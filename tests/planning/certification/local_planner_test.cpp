#include "planning/certification/local_planner.h"
#include "planning/space/interpolation.h"

#include "../toy_backend.h"
#include "geometry/input_error.h"

#include <gtest/gtest.h>

namespace {

using namespace rrrt::planning;
using rrrt::geometry::Bounds3;
using rrrt::geometry::Pose;
using rrrt::test::Box;
using rrrt::test::ToyBackend;
using V = Eigen::Vector3d;

Bounds3 cube(double h) {
  Bounds3 b;
  b.min = V(-h, -h, -h);
  b.max = V(h, h, h);
  return b;
}

Pose at(double x, double y = 0, double z = 0) { return Pose(V(x, y, z), Eigen::Quaterniond::Identity()); }

// A ball of radius 0.5 and a thin plate whose lower edge is 0.45 below the
// ball's path: the ball clips it for |x| < ~0.23 only.
struct Fixture {
  ToyBackend backend{0.5, {Box{V(-0.01, 0.45, -1), V(0.01, 3, 1)}}};
  Se3Space space{cube(10), backend.metric()};
  PlannerStatistics stats;
  MeteredBackend meter{backend, stats};
  LocalPlannerSettings settings() const {
    LocalPlannerSettings s;
    s.resolution = 1.0;
    s.contact_tolerance = 1e-3;
    s.certify_min_clearance = 1e-9;
    return s;
  }
};

TEST(LocalPlanner, GrazingBetweenDiscreteChecksIsCaughtByCertification) {
  Fixture f;
  LocalPlanner lp(f.space, f.meter, f.meter, f.settings(), f.stats);
  // Pure translation by 10: checks at x = -5.5 + k, i.e. at -0.5 and 0.5,
  // both outside the colliding stretch |x| < 0.23.
  const Pose a = at(-5.5), b = at(4.5);
  EXPECT_EQ(lp.intervals(a, b), 10u);
  EXPECT_TRUE(lp.check_motion(a, b));  // the discrete check misses it...
  const Certification c = lp.certify(a, b);
  EXPECT_EQ(c.outcome, CertificationOutcome::Collision) << c.reason;  // ...certification does not
  const double x = interpolate(a, b, c.s).translation.x();
  EXPECT_LE(std::abs(x), 0.24) << x;
  EXPECT_TRUE(f.backend.in_collision(interpolate(a, b, c.s)));
  // A finer resolution finds it discretely too.
  LocalPlannerSettings fine = f.settings();
  fine.resolution = 0.1;
  LocalPlanner lp_fine(f.space, f.meter, f.meter, fine, f.stats);
  EXPECT_FALSE(lp_fine.check_motion(a, b));
}

TEST(LocalPlanner, FreeMotionIsCertifiedAndClearanceIsReported) {
  Fixture f;
  LocalPlanner lp(f.space, f.meter, f.meter, f.settings(), f.stats);
  const Pose a(V(-5, -2, 0), Eigen::Quaterniond::Identity());
  const Pose b(V(5, -2, 0.5), Eigen::Quaterniond(Eigen::AngleAxisd(2.0, V(0, 1, 1).normalized())));
  const Certification c = lp.certify(a, b);
  EXPECT_EQ(c.outcome, CertificationOutcome::Certified) << c.reason;
  EXPECT_EQ(c.s, 1.0);
  EXPECT_GT(c.steps, 1u);
  EXPECT_NEAR(c.min_clearance, 2.45 - 0.5, 0.3);
  EXPECT_TRUE(lp.check_motion(a, b));
}

TEST(LocalPlanner, TangentMotionIsNeverCertified) {
  // The ball's surface touches the plate's edge exactly at x = 0.
  ToyBackend backend{0.5, {Box{V(-0.01, 0.5, -1), V(0.01, 3, 1)}}};
  const Se3Space space(cube(10), backend.metric());
  PlannerStatistics stats;
  MeteredBackend meter(backend, stats);
  LocalPlannerSettings s;
  s.resolution = 1;
  s.contact_tolerance = 1e-3;
  s.certify_min_clearance = 1e-7;
  s.certify_max_steps = 100000;
  LocalPlanner lp(space, meter, meter, s, stats);
  const Certification c = lp.certify(at(-5.5), at(4.5));
  EXPECT_NE(c.outcome, CertificationOutcome::Certified);
  EXPECT_FALSE(c.reason.empty());
}

// A wall at x in [2, 3]: the ball (r = 0.5) touches it when its centre is
// at x = 1.5. Checks every 0.25, contact bisected to 1e-4.
struct WallRig {
  ToyBackend backend{0.5, {Box{V(2, -5, -5), V(3, 5, 5)}}};
  Se3Space space{cube(10), backend.metric()};
  PlannerStatistics stats;
  MeteredBackend meter{backend, stats};
  static LocalPlannerSettings settings() {
    LocalPlannerSettings s;
    s.resolution = 0.25;
    s.contact_tolerance = 1e-4;
    return s;
  }
  LocalPlanner lp{space, meter, meter, settings(), stats};
};

TEST(LocalPlanner, ContactSearchFindsTheLastFreeConfigurationBeforeContact) {
  WallRig rig;
  LocalPlanner& lp = rig.lp;
  const PlannerStatistics& stats = rig.stats;
  const ContactSearch cs = lp.find_contact(at(-4), at(6));
  ASSERT_TRUE(cs.collided);
  EXPECT_TRUE(lp.is_valid(cs.last_free));
  EXPECT_LT(cs.last_free.translation.x(), 1.5);
  EXPECT_GT(cs.last_free.translation.x(), 1.5 - 1e-4);
  EXPECT_LE((cs.s_collision - cs.s_free) * 10, 1e-4 * (1 + 1e-9));
  EXPECT_FALSE(lp.is_valid(interpolate(at(-4), at(6), cs.s_collision)));
  // The contact configuration certifies (it is free with positive clearance).
  EXPECT_EQ(lp.certify(at(-4), cs.last_free).outcome, CertificationOutcome::Certified);
  // A free motion reports the target itself.
  const ContactSearch free = lp.find_contact(at(-4), at(1));
  EXPECT_FALSE(free.collided);
  EXPECT_EQ(free.last_free.translation, at(1).translation);
  // Both calls counted as linking.
  EXPECT_EQ(stats.linking_count, 2u);
  EXPECT_GT(stats.collision_count, 0u);
}

TEST(LocalPlanner, ContactSearchWithoutRefinementStopsAtTheLastValidCheck) {
  // Motion -4 -> 6 checked every 0.25 (40 intervals): x = 1.5 is a check,
  // at which the ball touches the wall.
  WallRig rig;
  LocalPlanner& lp = rig.lp;
  const PlannerStatistics& stats = rig.stats;
  const ContactSearch refined = lp.find_contact(at(-4), at(6));
  const std::uint64_t refined_queries = stats.collision_count;
  const ContactSearch coarse = lp.find_contact(at(-4), at(6), false);
  ASSERT_TRUE(coarse.collided);
  EXPECT_TRUE(lp.is_valid(coarse.last_free));
  EXPECT_DOUBLE_EQ(coarse.last_free.translation.x(), 1.25);  // the check before x = 1.5
  EXPECT_DOUBLE_EQ(coarse.s_free, 21.0 / 40.0);
  EXPECT_DOUBLE_EQ(coarse.s_collision, 22.0 / 40.0);
  EXPECT_LT(coarse.checks, refined.checks);
  EXPECT_LT(stats.collision_count - refined_queries, refined_queries);
  EXPECT_GT(refined.last_free.translation.x(), coarse.last_free.translation.x());
}

TEST(LocalPlanner, BisectionOrderFindsAMidMotionCollisionAtOnce) {
  ToyBackend backend{0.5, {Box{V(-0.2, -5, -5), V(0.2, 5, 5)}}};
  const Se3Space space(cube(100), backend.metric());
  PlannerStatistics stats;
  MeteredBackend meter(backend, stats);
  LocalPlannerSettings s;
  s.resolution = 0.01;
  LocalPlanner lp(space, meter, meter, s, stats);
  EXPECT_FALSE(lp.check_motion(at(-50), at(50)));
  EXPECT_EQ(stats.collision_count, 2u);  // b, then the midpoint
}

TEST(LocalPlanner, OutOfBoundsIsInvalid) {
  Fixture f;
  LocalPlanner lp(f.space, f.meter, f.meter, f.settings(), f.stats);
  EXPECT_FALSE(lp.is_valid(at(11)));
  EXPECT_FALSE(lp.check_motion(at(0, -5), at(11, -5)));
  const ContactSearch cs = lp.find_contact(at(0, -5), at(12, -5));
  ASSERT_TRUE(cs.collided);
  EXPECT_LE(cs.last_free.translation.x(), 10.0);
  EXPECT_GT(cs.last_free.translation.x(), 9.99);
  EXPECT_EQ(lp.certify(at(0, -5), at(11, -5)).outcome, CertificationOutcome::Collision);
}

TEST(LocalPlanner, NoClearanceQueryMeansNotCertified) {
  Fixture f;
  f.backend.set_distance_supported(false);
  LocalPlanner lp(f.space, f.meter, f.meter, f.settings(), f.stats);
  const Certification c = lp.certify(at(-5, -3), at(5, -3));
  EXPECT_EQ(c.outcome, CertificationOutcome::NotCertified);
  EXPECT_TRUE(c.unsupported);
  EXPECT_NE(c.reason.find("clearance"), std::string::npos) << c.reason;
}

TEST(LocalPlanner, InterruptedCertificationSaysSo) {
  Fixture f;
  const LocalPlannerSettings s = f.settings();
  const Termination now = Termination::iterations(0);
  const Progress p;
  // Grazing-close motion needs many steps; the condition fires at step 64.
  ToyBackend near{0.5, {Box{V(-0.01, 0.5 + 1e-6, -1), V(0.01, 3, 1)}}};
  const Se3Space space(cube(10), near.metric());
  PlannerStatistics stats;
  MeteredBackend meter(near, stats);
  LocalPlanner lp2(space, meter, meter, s, stats);
  const Certification c = lp2.certify(at(-5.5), at(4.5), &now, &p);
  EXPECT_EQ(c.outcome, CertificationOutcome::NotCertified);
  EXPECT_TRUE(c.interrupted);
  EXPECT_EQ(c.steps, 63u);
}

TEST(LocalPlanner, BadSettingsThrow) {
  Fixture f;
  LocalPlannerSettings s = f.settings();
  s.resolution = 0;
  EXPECT_THROW(LocalPlanner(f.space, f.meter, f.meter, s, f.stats), rrrt::InputError);
  s = f.settings();
  s.contact_tolerance = -1;
  EXPECT_THROW(LocalPlanner(f.space, f.meter, f.meter, s, f.stats), rrrt::InputError);
}

// Certifying a found path is the price of the answer, not of finding it:
// search_work (what a race by work compares) leaves it out.
TEST(LocalPlanner, CertificationIsNotSearchWork) {
  Fixture f;
  LocalPlanner lp(f.space, f.meter, f.meter, f.settings(), f.stats);
  const Pose a(V(-5, -2, 0), Eigen::Quaterniond::Identity());
  const Pose b(V(5, -2, 0.5), Eigen::Quaterniond(Eigen::AngleAxisd(2.0, V(0, 1, 1).normalized())));
  EXPECT_TRUE(lp.check_motion(a, b));  // the search's discrete checks
  const std::uint64_t searched = search_work(f.stats);
  EXPECT_GT(searched, 0u);
  const std::uint64_t queries_before = f.stats.collision_count + f.stats.clearance_count;
  const Certification c = lp.certify(a, b);
  ASSERT_EQ(c.outcome, CertificationOutcome::Certified) << c.reason;
  EXPECT_EQ(f.stats.collision_count + f.stats.clearance_count, queries_before + c.collision_queries + c.steps);
  EXPECT_EQ(f.stats.certification_work,
            query_work(c.collision_tests, c.clearance_tests, c.collision_queries + c.steps));
  EXPECT_GT(f.stats.certification_work, 0u);
  EXPECT_EQ(search_work(f.stats), searched);
}

}  // namespace

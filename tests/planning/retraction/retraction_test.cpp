// The retraction step on hand-built scenes, with the exact backend.
#include "planning/retraction/retraction.h"

#include "../same_tree.h"
#include "../slot_scene.h"
#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include <map>

namespace {

using namespace rrrt::planning;
using namespace rrrt::test::slot;
using rrrt::test::expect_same_tree;

class RetractionStrategies : public ::testing::TestWithParam<CandidateStrategy> {};

// A cube pushed 0.2 into a slab (top face z = 0): the generalized
// penetration depth under DISP is the translational depth 0.2.
TEST_P(RetractionStrategies, CubeInSlabConvergesToTheTranslationalDepth) {
  Fixture f({{V(-4, -4, -1), V(4, 4, 0)}});
  const Pose q_r = at(0.3, 0.1, 0.3);  // bottom at z = -0.2
  ASSERT_TRUE(f.backend->in_collision(q_r));
  const Pose guess = at(0.3, 0.1, 1.5);
  const RetractionOutcome out = f.retract(q_r, guess, GetParam(), 50);
  ASSERT_FALSE(out.sequence.empty());
  f.expect_valid_sequence(out, q_r);
  EXPECT_FALSE(out.reached_target);
  const double pd = out.sequence.back().disp_to_target;
  EXPECT_GE(pd, 0.2 - 1e-12);  // never below the true depth: the configuration is free
  EXPECT_LT(pd, 0.2 + 5e-3);
  EXPECT_GT(f.stats.contact_count, 0u);
}

// A slot 1.1 wide (x in [-0.55, 0.55], below z = 0) and a sample inside it
// that overlaps the right wall by 0.05: the retraction slides the cube down
// into the slot, ending within the overlap of the sample.
TEST_P(RetractionStrategies, SlidesIntoANarrowSlot) {
  Fixture f({{V(-3, -3, -3), V(-0.55, 3, 0)}, {V(0.55, -3, -3), V(3, 3, 0)}});
  const Pose q_r = at(0.1, 0, -1.5);
  ASSERT_TRUE(f.backend->in_collision(q_r));
  const RetractionOutcome out = f.retract(q_r, at(0, 0, 1.5), GetParam(), 30);
  ASSERT_FALSE(out.sequence.empty());
  f.expect_valid_sequence(out, q_r);
  int inside = 0;
  for (const auto& q : out.sequence) inside += q.pose.translation.z() + 0.5 < 0 ? 1 : 0;  // bottom below the slot top
  EXPECT_GE(inside, 2);
  EXPECT_LT(out.sequence.back().disp_to_target, 0.05 + 0.05);
}

INSTANTIATE_TEST_SUITE_P(Strategies, RetractionStrategies,
                         ::testing::Values(CandidateStrategy::RandomProjection,
                                           CandidateStrategy::QuadraticProjection));

TEST(Retraction, FreeReachableTargetEndsTheSequence) {
  Fixture f({{V(-4, -4, -1), V(4, 4, 0)}});
  const RetractionOutcome out = f.retract(at(1, 1, 2), at(0, 0, 2), CandidateStrategy::RandomProjection, 5);
  ASSERT_EQ(out.sequence.size(), 1u);
  EXPECT_TRUE(out.reached_target);
  EXPECT_EQ(out.sequence.front().disp_to_target, 0.0);
}

}  // namespace

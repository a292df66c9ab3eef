#include "planning/retraction/contact_space_search.h"
#include "planning/retraction/small_qp.h"
#include "planning/retraction/twist.h"

#include <gtest/gtest.h>

#include <random>

using namespace rrrt::planning;
using rrrt::geometry::Pose;

namespace {

std::vector<Eigen::Vector3d> unit_cube_corners() {
  std::vector<Eigen::Vector3d> c;
  for (int i = 0; i < 8; ++i) c.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
  return c;
}

}  // namespace

TEST(Twist, ApplyAndBetweenAreInverse) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n;
  for (int k = 0; k < 100; ++k) {
    const Pose a(Eigen::Vector3d(n(rng), n(rng), n(rng)), Eigen::Quaterniond::UnitRandom());
    const Pose b(Eigen::Vector3d(n(rng), n(rng), n(rng)), Eigen::Quaterniond::UnitRandom());
    const Pose c = apply_twist(a, twist_between(a, b));
    EXPECT_LT((c.translation - b.translation).norm(), 1e-12);
    EXPECT_LT(c.rotation.angularDistance(b.rotation), 1e-9);
  }
}

TEST(Twist, PointJacobianIsFirstOrderMotion) {
  const Pose pose(Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY())));
  const Eigen::Vector3d body(0.4, -0.2, 0.7);
  Twist xi;
  xi << 0.1, -0.2, 0.05, 0.3, -0.1, 0.2;
  const double h = 1e-6;
  const Eigen::Vector3d moved = apply_twist(pose, h * xi).apply(body);
  const Eigen::Vector3d predicted =
      pose.apply(body) + h * point_motion_jacobian(pose.apply(body), pose.translation) * xi;
  EXPECT_LT((moved - predicted).norm(), 1e-11);
}

TEST(SmallQp, ProjectsOntoHalfSpaceExactly) {
  // min |x - z|^2 s.t. x0 >= 1, from z = (0, 2): answer (1, 2).
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd a(1, 2);
  a << 1, 0;
  Eigen::VectorXd b(1);
  b << 1;
  const auto r = project_onto_polyhedron(m, Eigen::Vector2d(0, 2), a, b);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 1, 1e-12);
  EXPECT_NEAR(r.x[1], 2, 1e-12);
}

TEST(SmallQp, CornerOfTwoConstraintsAndMetric) {
  // x >= 1 and y >= 1 from z = 0 in a skewed metric: the corner (1, 1).
  Eigen::MatrixXd m(2, 2);
  m << 2, 0.5, 0.5, 1;
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(2, 2);
  const auto r = project_onto_polyhedron(m, Eigen::Vector2d::Zero(), a, Eigen::Vector2d(1, 1));
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 1, 1e-8);
  EXPECT_NEAR(r.x[1], 1, 1e-8);
  EXPECT_LE(r.max_violation, 1e-8);
}

TEST(SmallQp, FeasiblePointIsUnchanged) {
  Eigen::MatrixXd a(1, 2);
  a << 1, 1;
  const auto r =
      project_onto_polyhedron(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(3, 4), a, Eigen::VectorXd::Ones(1));
  EXPECT_EQ(r.x, Eigen::VectorXd(Eigen::Vector2d(3, 4)));
  EXPECT_EQ(r.sweeps, 0);
}

// Random polyhedra around a known interior point in n dimensions, every row
// repeated (contact queries report near-duplicate pairs): the result is
// feasible, and no random feasible point is closer to z in the metric.
void expect_optimal_with_redundant_rows(int n) {
  std::mt19937 gen(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::MatrixXd l = Eigen::MatrixXd::Identity(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) l(i, j) = 0.3 * normal(gen);
    const Eigen::MatrixXd m = l * l.transpose();
    const int rows = 12;
    Eigen::MatrixXd a(2 * rows, n);
    Eigen::VectorXd b(2 * rows);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < n; ++j) a(i, j) = normal(gen);
      b[i] = -1 - std::abs(normal(gen));  // the origin is strictly inside
      a.row(rows + i) = a.row(i) * (1 + 1e-9 * i);
      b[rows + i] = b[i] * (1 + 1e-9 * i);
    }
    Eigen::VectorXd z(n);
    for (int j = 0; j < n; ++j) z[j] = 4 * normal(gen);
    const auto r = project_onto_polyhedron(m, z, a, b);
    ASSERT_TRUE(r.converged) << "trial " << trial;
    EXPECT_LE(r.max_violation, 1e-8) << "trial " << trial;
    const double best = (r.x - z).dot(m * (r.x - z));
    for (int k = 0; k < 200; ++k) {
      // Points on the segment from the optimum toward a random interior point stay feasible.
      Eigen::VectorXd y = r.x;
      for (int j = 0; j < n; ++j) y[j] += 0.05 * normal(gen);
      if (((a * y - b).array() < 0).any()) continue;
      EXPECT_GE((y - z).dot(m * (y - z)), best - 1e-9) << "trial " << trial;
    }
  }
}

TEST(SmallQp, RedundantRowsIn6dGiveTheOptimum) { expect_optimal_with_redundant_rows(6); }

// Above 6 dimensions the projection keeps its active set on the heap (the
// general path; the retraction's n = 6 takes the fixed-capacity one).
TEST(SmallQp, RedundantRowsIn8dGiveTheOptimum) { expect_optimal_with_redundant_rows(8); }

TEST(SmallQp, InfeasibleSystemIsReported) {
  // x >= 1 and x <= 0.
  Eigen::MatrixXd a(2, 1);
  a << 1, -1;
  const auto r =
      project_onto_polyhedron(Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Zero(1), a, Eigen::Vector2d(1, 0));
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.max_violation, 0);
}

class ContactSpaceSearch : public ::testing::TestWithParam<CandidateStrategy> {};

// A unit cube resting on the plane z = 0 (bottom face touching): four
// vertex-face constraints, g = z of each bottom corner, J = n^T A_p. The
// target lies below the plane and to the side: candidates must slide, keep
// every linearized separation >= margin and stay in the trust region.
TEST_P(ContactSpaceSearch, CandidatesSlideAlongTheFloor) {
  ContactSpaceQuery q;
  q.contact_pose = Pose(Eigen::Vector3d(0, 0, 0.5), Eigen::Quaterniond::Identity());
  q.target = Pose(Eigen::Vector3d(2, 0, -1), Eigen::Quaterniond::Identity());
  q.hull_body = unit_cube_corners();
  q.hull_radius = std::sqrt(0.75);
  for (const auto& c : q.hull_body) {
    if (c.z() > 0) continue;
    LinearizedConstraint k;
    k.value = 0;
    k.jacobian = Eigen::Vector3d::UnitZ().transpose() *
                 point_motion_jacobian(q.contact_pose.apply(c), q.contact_pose.translation);
    q.constraints.push_back(k);
  }
  ContactSpaceSearchSettings s;
  s.trust_region = 0.5;
  s.margin = 1e-3;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  const auto candidates = contact_space_candidates(q, s, GetParam(), [&] { return n(rng); });
  ASSERT_FALSE(candidates.empty());
  double best_x = -1;
  for (const auto& xi : candidates) {
    EXPECT_LE(twist_disp_bound(xi, q.hull_radius), s.trust_region * (1 + 1e-9));
    for (const auto& k : q.constraints) EXPECT_GE(k.value + k.jacobian * xi, s.margin - 1e-9);
    best_x = std::max(best_x, xi[0]);
  }
  // Some candidate moves toward the target along the floor.
  EXPECT_GT(best_x, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Strategies, ContactSpaceSearch,
                         ::testing::Values(CandidateStrategy::RandomProjection,
                                           CandidateStrategy::QuadraticProjection));

TEST(ContactSpaceSearchQp, SurrogateReachesAnUnconstrainedTarget) {
  // No constraints, target within the trust region: the QP lands on it.
  ContactSpaceQuery q;
  q.contact_pose = Pose();
  q.target =
      Pose(Eigen::Vector3d(0.05, 0.02, 0), Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ())));
  q.hull_body = unit_cube_corners();
  q.hull_radius = std::sqrt(0.75);
  ContactSpaceSearchSettings s;
  s.trust_region = 1;
  const auto c = contact_space_candidates(q, s, CandidateStrategy::QuadraticProjection, [] { return 0.0; });
  ASSERT_EQ(c.size(), 3u);
  const Pose reached = apply_twist(q.contact_pose, c[0]);
  EXPECT_LT((reached.translation - q.target.translation).norm(), 1e-9);
  EXPECT_LT(reached.rotation.angularDistance(q.target.rotation), 1e-9);
}

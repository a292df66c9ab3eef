#include "planning/retraction/contact_space_search.h"

#include "planning/retraction/small_qp.h"

#include <algorithm>
#include <cmath>

namespace rrrt::planning {

double twist_disp_bound(const Twist& xi, double hull_radius) {
  return xi.head<3>().norm() + hull_radius * xi.tail<3>().norm();
}

namespace {

/// Constraint rows A xi >= b: the contacts, then the trust region as a box
/// (|v_k| <= rho / (2 sqrt 3), |w_k| <= rho / (2 sqrt 3 r)), inside which
/// |v| + r|w| <= rho, so that no projected candidate needs rescaling (which
/// could break the contact rows).
void constraint_rows(const ContactSpaceQuery& q, const ContactSpaceSearchSettings& s, Eigen::MatrixXd& a,
                     Eigen::VectorXd& b) {
  const auto n = static_cast<Eigen::Index>(q.constraints.size());
  a.setZero(n + 12, 6);
  b.setZero(n + 12);
  for (Eigen::Index i = 0; i < n; ++i) {
    a.row(i) = q.constraints[static_cast<std::size_t>(i)].jacobian;
    b[i] = s.margin - q.constraints[static_cast<std::size_t>(i)].value;
  }
  const double r = std::max(q.hull_radius, 1e-12);
  for (int k = 0; k < 6; ++k) {
    const double limit = (k < 3 ? s.trust_region : s.trust_region / r) / (2 * std::sqrt(3.0));
    a(n + 2 * k, k) = 1;
    b[n + 2 * k] = -limit;
    a(n + 2 * k + 1, k) = -1;
    b[n + 2 * k + 1] = -limit;
  }
}

Twist clip_to_trust_region(const Twist& xi, double radius, double trust_region) {
  const double bound = twist_disp_bound(xi, radius);
  return bound > trust_region ? Twist(xi * (trust_region / bound)) : xi;
}

}  // namespace

std::vector<Twist> contact_space_candidates(const ContactSpaceQuery& q, const ContactSpaceSearchSettings& s,
                                            CandidateStrategy strategy, const std::function<double()>& normal) {
  std::vector<Eigen::Vector3d> world_points;
  world_points.reserve(q.hull_body.size());
  for (const auto& p : q.hull_body) world_points.push_back(q.contact_pose.apply(p));
  const Eigen::Matrix<double, 6, 6> metric = object_norm_metric(world_points, q.contact_pose.translation);
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  constraint_rows(q, s, a, b);
  const double r = std::max(q.hull_radius, 1e-12);

  const PolyhedronProjection region(metric, a, b);
  std::vector<Twist> out;
  auto add_projection = [&](const Twist& z) {
    // At most 200 active-set changes; a candidate the solver could not
    // place in the region (infeasible rows) is dropped.
    const ProjectionResult p = region.project(z, 200, 1e-9);
    if (p.x.allFinite() && (p.converged || p.max_violation <= 1e-9 * std::max(1.0, s.trust_region))) out.push_back(p.x);
  };

  if (strategy == CandidateStrategy::QuadraticProjection) {
    // The object-norm projection of the exact twist to q_r, i.e. the
    // minimizer of the mean squared hull-point displacement to q_r (to first
    // order) over the region; and shrunk copies, since the linear model is
    // best near q_c.
    const Twist z = twist_between(q.contact_pose, q.target);
    for (const double f : {1.0, 0.5, 0.25}) add_projection(z * f);
    return out;
  }

  const Twist to_goal = clip_to_trust_region(twist_between(q.contact_pose, q.target), r, s.trust_region);
  const double noise_v = s.spread * s.trust_region / 2;
  const double noise_w = s.spread * s.trust_region / (2 * r);
  for (int k = 0; k < s.candidates; ++k) {
    // Candidate k: a fraction of the way to the goal plus isotropic noise.
    const double along = static_cast<double>(k + 1) / s.candidates;
    Twist z = along * to_goal;
    for (int j = 0; j < 6; ++j) z[j] += (j < 3 ? noise_v : noise_w) * normal();
    add_projection(z);
  }
  return out;
}

}  // namespace rrrt::planning

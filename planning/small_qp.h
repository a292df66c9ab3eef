#pragma once
// A small dense convex QP: metric projection onto a polyhedron.
#include <Eigen/Core>

namespace rrrt::planning {

struct ProjectionResult {
  Eigen::VectorXd x;
  double max_violation = 0;  ///< max_i (b_i - A_i x), <= 0 when feasible
  int sweeps = 0;
  bool converged = false;
};

/// Solves min (x - z)^T M (x - z) subject to A x >= b, with M symmetric
/// positive definite (n x n, n small: the retraction uses n = 6), by
/// Hildreth's dual coordinate ascent: lambda_i <- max(0, lambda_i - ((P
/// lambda)_i + r_i) / P_ii) with P = A M^-1 A^T, r = A z - b, and
/// x = z + M^-1 A^T lambda. Converges for any feasible system, including
/// redundant constraints; stops when no multiplier moves by more than `tol`
/// (relative) or after `max_sweeps`. An infeasible system returns the last
/// iterate with max_violation > 0. Floating point throughout: callers that
/// need a guarantee (the retraction) verify the result exactly afterwards.
ProjectionResult project_onto_polyhedron(const Eigen::MatrixXd& metric, const Eigen::VectorXd& z,
                                         const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                         int max_sweeps = 500, double tol = 1e-10);

/// The same projection for many points z onto one polyhedron: M^-1 A^T and
/// P are factored once (the retraction projects every candidate onto the
/// region of one contact query).
class PolyhedronProjection {
 public:
  PolyhedronProjection(const Eigen::MatrixXd& metric, const Eigen::MatrixXd& a, const Eigen::VectorXd& b);
  ProjectionResult project(const Eigen::VectorXd& z, int max_sweeps = 500, double tol = 1e-10) const;

 private:
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_;
  Eigen::MatrixXd s_;  // M^-1 A^T
  Eigen::MatrixXd p_;  // A M^-1 A^T
};

}  // namespace rrrt::planning

#pragma once
// A small dense convex QP: metric projection onto a polyhedron.
#include <Eigen/Core>

namespace rrrt::planning {

struct ProjectionResult {
  Eigen::VectorXd x;
  double max_violation = 0;  ///< max_i (b_i - A_i x), <= 0 when feasible
  int sweeps = 0;            ///< active-set changes (0: z was feasible)
  bool converged = false;    ///< x is the projection (false: infeasible, or out of steps)
};

/// Solves min (x - z)^T M (x - z) subject to A x >= b, with M symmetric
/// positive definite (n x n, n small: the retraction uses n = 6), by the
/// dual active-set method of Goldfarb and Idnani (Math. Programming 27,
/// 1983): start from the unconstrained minimum z, add the most violated row,
/// step along the primal direction that keeps the active rows, and drop a
/// row whose multiplier would turn negative. It ends in finitely many steps
/// at the exact optimum (up to rounding), also with redundant rows (a row
/// dependent on the active ones is handled by a pure dual step); an
/// infeasible system, or `max_steps` changes of the active set, returns the
/// last iterate with converged = false. A row counts as satisfied within
/// `tol` x max(1, |A z - b|_inf). Floating point throughout: callers that
/// need a guarantee (the retraction) verify the result exactly afterwards.
ProjectionResult project_onto_polyhedron(const Eigen::MatrixXd& metric, const Eigen::VectorXd& z,
                                         const Eigen::MatrixXd& a, const Eigen::VectorXd& b, int max_steps = 500,
                                         double tol = 1e-10);

/// The same projection for many points z onto one polyhedron: M^-1 A^T and
/// P = A M^-1 A^T are factored once (the retraction projects every candidate
/// onto the region of one contact query).
class PolyhedronProjection {
 public:
  PolyhedronProjection(const Eigen::MatrixXd& metric, const Eigen::MatrixXd& a, const Eigen::VectorXd& b);
  ProjectionResult project(const Eigen::VectorXd& z, int max_steps = 500, double tol = 1e-10) const;

 private:
  template <int kMax>
  ProjectionResult project_in(const Eigen::VectorXd& z, int max_steps, double tol) const;

  Eigen::MatrixXd a_;
  Eigen::MatrixXd at_;  // A^T: column i is row i, contiguous for the row scans
  Eigen::VectorXd b_;
  Eigen::MatrixXd s_;  // M^-1 A^T: column i is row i's primal direction
  Eigen::MatrixXd p_;  // A M^-1 A^T: the rows' inner products in the metric's inverse
};

}  // namespace rrrt::planning

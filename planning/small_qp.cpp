#include "planning/small_qp.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace rrrt::planning {

ProjectionResult project_onto_polyhedron(const Eigen::MatrixXd& metric, const Eigen::VectorXd& z,
                                         const Eigen::MatrixXd& a, const Eigen::VectorXd& b, int max_sweeps,
                                         double tol) {
  ProjectionResult out;
  const Eigen::LDLT<Eigen::MatrixXd> m(metric);
  const Eigen::MatrixXd s = m.solve(a.transpose());  // M^-1 A^T, n x m
  const Eigen::MatrixXd p = a * s;                   // m x m
  const Eigen::VectorXd r = a * z - b;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(a.rows());
  Eigen::VectorXd p_lambda = Eigen::VectorXd::Zero(a.rows());
  out.converged = (r.array() >= 0).all();
  for (; !out.converged && out.sweeps < max_sweeps; ++out.sweeps) {
    double largest_step = 0;
    double largest_lambda = 0;
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const double pii = p(i, i);
      if (!(pii > 0)) continue;  // a zero row: nothing to project
      const double updated = std::max(0.0, lambda[i] - (p_lambda[i] + r[i]) / pii);
      const double step = updated - lambda[i];
      if (step != 0) {
        p_lambda += p.col(i) * step;
        lambda[i] = updated;
      }
      largest_step = std::max(largest_step, std::abs(step));
      largest_lambda = std::max(largest_lambda, updated);
    }
    if (largest_step <= tol * std::max(1.0, largest_lambda)) out.converged = true;
  }
  out.x = z + s * lambda;
  out.max_violation = a.rows() ? (b - a * out.x).maxCoeff() : 0.0;
  return out;
}

}  // namespace rrrt::planning

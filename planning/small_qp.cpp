#include "planning/small_qp.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace rrrt::planning {

PolyhedronProjection::PolyhedronProjection(const Eigen::MatrixXd& metric, const Eigen::MatrixXd& a,
                                           const Eigen::VectorXd& b)
    : a_(a), b_(b), s_(Eigen::LDLT<Eigen::MatrixXd>(metric).solve(a.transpose())), p_(a * s_) {}

ProjectionResult PolyhedronProjection::project(const Eigen::VectorXd& z, int max_sweeps, double tol) const {
  ProjectionResult out;
  const Eigen::VectorXd r = a_ * z - b_;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(a_.rows());
  Eigen::VectorXd p_lambda = Eigen::VectorXd::Zero(a_.rows());
  out.converged = (r.array() >= 0).all();
  for (; !out.converged && out.sweeps < max_sweeps; ++out.sweeps) {
    double largest_step = 0;
    double largest_lambda = 0;
    for (Eigen::Index i = 0; i < a_.rows(); ++i) {
      const double pii = p_(i, i);
      if (!(pii > 0)) continue;  // a zero row: nothing to project
      const double updated = std::max(0.0, lambda[i] - (p_lambda[i] + r[i]) / pii);
      const double step = updated - lambda[i];
      if (step != 0) {
        p_lambda += p_.col(i) * step;
        lambda[i] = updated;
      }
      largest_step = std::max(largest_step, std::abs(step));
      largest_lambda = std::max(largest_lambda, updated);
    }
    if (largest_step <= tol * std::max(1.0, largest_lambda)) out.converged = true;
  }
  out.x = z + s_ * lambda;
  out.max_violation = a_.rows() ? (b_ - a_ * out.x).maxCoeff() : 0.0;
  return out;
}

ProjectionResult project_onto_polyhedron(const Eigen::MatrixXd& metric, const Eigen::VectorXd& z,
                                         const Eigen::MatrixXd& a, const Eigen::VectorXd& b, int max_sweeps,
                                         double tol) {
  return PolyhedronProjection(metric, a, b).project(z, max_sweeps, tol);
}

}  // namespace rrrt::planning

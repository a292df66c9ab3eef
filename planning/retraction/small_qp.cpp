#include "planning/retraction/small_qp.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rrrt::planning {

PolyhedronProjection::PolyhedronProjection(const Eigen::MatrixXd& metric, const Eigen::MatrixXd& a,
                                           const Eigen::VectorXd& b)
    : a_(a), at_(a.transpose()), b_(b), s_(Eigen::LDLT<Eigen::MatrixXd>(metric).solve(at_)), p_(a * s_) {}

namespace {

/// Row `row` (n contiguous coefficients) times x, summed left to right as
/// Eigen sums a row of a column-major matrix: the same value, without the
/// strided reads.
double row_times(const double* row, const double* x, Eigen::Index n) {
  if (n == 0) return 0.0;
  double v = row[0] * x[0];
  for (Eigen::Index j = 1; j < n; ++j) v += row[j] * x[j];
  return v;
}

}  // namespace

// Goldfarb-Idnani with x = z + S lambda throughout (lambda: the multipliers,
// nonzero on the active set K only). With the rows K active, adding row p
// moves x along d = S_p - S_K r, r = P_KK^-1 P_Kp, which keeps every active
// row's value and changes row p's at the rate P_pp - P_pK r; the multipliers
// move as lambda_K -= t r, lambda_p += t. Everything comes from P and S, and
// |K| <= n, so each step solves one small dense system afresh.
//
// kMax bounds n (Eigen::Dynamic: any n): the active set and the step's
// vectors then live on the stack, which saves the allocations that cost as
// much as the arithmetic at n = 6; the arithmetic is the same.
template <int kMax>
ProjectionResult PolyhedronProjection::project_in(const Eigen::VectorXd& z, int max_steps, double tol) const {
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1>;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>;
  ProjectionResult out;
  const Eigen::Index m = a_.rows();
  const Eigen::Index n = s_.rows();
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
  Vec x = z;
  const double feasible_to = tol * std::max(1.0, m ? (a_ * z - b_).cwiseAbs().maxCoeff() : 0.0);
  std::vector<Eigen::Index> active;
  active.reserve(static_cast<std::size_t>(n) + 1);
  out.converged = true;
  for (;;) {
    Eigen::Index p = -1;
    double worst = -feasible_to;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (!(p_(i, i) > 0)) continue;  // a zero row: nothing to project
      const double value = row_times(at_.col(i).data(), x.data(), n) - b_[i];
      if (value < worst) worst = value, p = i;
    }
    if (p < 0) break;
    bool added = false;
    while (!added && out.converged) {
      if (out.sweeps >= max_steps) {
        out.converged = false;
        break;
      }
      ++out.sweeps;
      const auto k = static_cast<Eigen::Index>(active.size());
      // P is symmetric, so P_pK = P_Kp^T: rate = P_pp - P_Kp . r.
      Vec r = Vec::Zero(k);
      double rate = p_(p, p);
      if (k > 0) {
        Mat pkk(k, k);
        Vec pkp(k);
        for (Eigen::Index u = 0; u < k; ++u) {
          pkp[u] = p_(active[u], p);
          for (Eigen::Index v = 0; v < k; ++v) pkk(u, v) = p_(active[u], active[v]);
        }
        r = pkk.ldlt().solve(pkp);
        rate -= pkp.dot(r);
      }
      Vec d = s_.col(p);
      for (Eigen::Index u = 0; u < k; ++u) d -= s_.col(active[u]) * r[u];
      // Full step: row p becomes active. None when p depends on the active rows.
      const double violation = b_[p] - row_times(at_.col(p).data(), x.data(), n);
      const double t_full = rate > 1e-12 * p_(p, p) ? violation / rate : std::numeric_limits<double>::infinity();
      // Partial step: the first active multiplier to reach zero.
      double t_part = std::numeric_limits<double>::infinity();
      Eigen::Index drop = -1;
      for (Eigen::Index u = 0; u < k; ++u)
        if (r[u] > 0 && lambda[active[u]] / r[u] < t_part) t_part = lambda[active[u]] / r[u], drop = u;
      const double t = std::min(t_full, t_part);
      if (!std::isfinite(t)) {
        out.converged = false;  // infeasible: row p cannot be met with the active rows kept
        break;
      }
      if (std::isfinite(t_full)) x += t * d;  // else a pure dual step: row p depends on the active rows
      for (Eigen::Index u = 0; u < k; ++u) lambda[active[u]] = std::max(0.0, lambda[active[u]] - t * r[u]);
      lambda[p] += t;
      if (t == t_full) {
        active.push_back(p);
        added = true;
        if (static_cast<Eigen::Index>(active.size()) > n) out.converged = false;  // rounding made them dependent

      } else {
        lambda[active[static_cast<std::size_t>(drop)]] = 0;
        active.erase(active.begin() + drop);
      }
    }
    if (!out.converged) break;
  }
  out.x = z + s_ * lambda;
  out.max_violation = m ? (b_ - a_ * out.x).maxCoeff() : 0.0;
  return out;
}

ProjectionResult PolyhedronProjection::project(const Eigen::VectorXd& z, int max_steps, double tol) const {
  // At most n rows are active (one more ends the solve), so kMax = 6 holds them.
  return s_.rows() <= 6 ? project_in<6>(z, max_steps, tol) : project_in<Eigen::Dynamic>(z, max_steps, tol);
}

ProjectionResult project_onto_polyhedron(const Eigen::MatrixXd& metric, const Eigen::VectorXd& z,
                                         const Eigen::MatrixXd& a, const Eigen::VectorXd& b, int max_steps,
                                         double tol) {
  return PolyhedronProjection(metric, a, b).project(z, max_steps, tol);
}

}  // namespace rrrt::planning

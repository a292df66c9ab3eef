#include "geometry/disp.h"

#include "geometry/convex_hull.h"
#include "geometry/input_error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrrt::geometry {

namespace {

// Relative and absolute rounding margins applied to the bounds, so that
// lower_bound() <= distance() <= upper_bound() holds for the computed values
// (the mathematical inequalities hold exactly; the margins absorb rounding).
constexpr double kRelMargin = 1e-12;

// Axes along which the hull's weighted standard deviation is below this
// fraction of its size are treated as flat (the hull is planar or a segment).
constexpr double kFlatRatio = 1e-10;

// Multiplicative D-optimal design (Titterington): stop when every lifted
// point's variance function is within this factor of the optimum m (the
// Kiefer-Wolfowitz value), or after kDesignIterations.
constexpr double kDesignTolerance = 1e-3;
constexpr int kDesignIterations = 1000;

// Weights of a D-optimal design on the hull vertices in their affine span
// (`basis` columns, orthonormal, body frame, about `origin`). Deterministic.
std::vector<double> d_optimal_weights(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& origin,
                                      const Eigen::MatrixXd& basis) {
  const std::size_t n = pts.size();
  const int m = static_cast<int>(basis.cols()) + 1;
  std::vector<double> w(n, 1.0 / static_cast<double>(n));
  if (m == 1) return w;
  Eigen::MatrixXd x(m, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    x(0, static_cast<Eigen::Index>(i)) = 1.0;
    x.block(1, static_cast<Eigen::Index>(i), m - 1, 1) = basis.transpose() * (pts[i] - origin);
  }
  std::vector<double> g(n);
  for (int it = 0; it < kDesignIterations; ++it) {
    Eigen::MatrixXd mm = Eigen::MatrixXd::Zero(m, m);
    for (std::size_t i = 0; i < n; ++i)
      mm += w[i] * x.col(static_cast<Eigen::Index>(i)) * x.col(static_cast<Eigen::Index>(i)).transpose();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(mm);
    double gmax = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::VectorXd xi = x.col(static_cast<Eigen::Index>(i));
      g[i] = xi.dot(ldlt.solve(xi));
      gmax = std::max(gmax, g[i]);
    }
    if (!(gmax > m * (1 + kDesignTolerance))) break;
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      w[i] *= g[i] / m;
      sum += w[i];
    }
    for (auto& wi : w) wi /= sum;  // sum is 1 in exact arithmetic
  }
  return w;
}

std::vector<Eigen::Vector3d> referenced_vertices(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return mesh.vertices;
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles)
    for (int k : t)
      if (k >= 0 && static_cast<std::size_t>(k) < used.size()) used[static_cast<std::size_t>(k)] = 1;
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i]) out.push_back(mesh.vertices[i]);
  return out;
}

// |m p + dt|^2 for p = (x, y, z): the one place DISP's per-vertex arithmetic is written.
inline double displacement_sq(const Eigen::Matrix3d& m, const Eigen::Vector3d& dt, double x, double y, double z) {
  const double dx = m(0, 0) * x + m(0, 1) * y + m(0, 2) * z + dt.x();
  const double dy = m(1, 0) * x + m(1, 1) * y + m(1, 2) * z + dt.y();
  const double dz = m(2, 0) * x + m(2, 1) * y + m(2, 2) * z + dt.z();
  return dx * dx + dy * dy + dz * dz;
}

// Vertices per cluster of the hull (at most; see DispMetric::distance).
constexpr std::size_t kClusterSize = 16;

// Splits order[begin, end) at the median of its widest axis until each part
// has at most kClusterSize vertices; appends the parts to `out` in order.
void split_clusters(const std::vector<Eigen::Vector3d>& points, std::vector<std::size_t>& order, std::size_t begin,
                    std::size_t end, std::vector<std::pair<std::size_t, std::size_t>>& out) {
  if (end - begin <= kClusterSize) {
    out.emplace_back(begin, end);
    return;
  }
  Eigen::Vector3d lo = points[order[begin]], hi = lo;
  for (std::size_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin(points[order[i]]);
    hi = hi.cwiseMax(points[order[i]]);
  }
  Eigen::Index axis = 0;
  (hi - lo).maxCoeff(&axis);
  const std::size_t mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(begin), order.begin() + static_cast<std::ptrdiff_t>(mid),
                   order.begin() + static_cast<std::ptrdiff_t>(end), [&](std::size_t x, std::size_t y) {
                     return points[x][axis] < points[y][axis] || (points[x][axis] == points[y][axis] && x < y);
                   });
  split_clusters(points, order, begin, mid, out);
  split_clusters(points, order, mid, end, out);
}

// Mean, covariance and largest squared distance from the mean of the hull
// vertices, each weighted alike.
struct UniformSpread {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  double size2 = 0;
};

UniformSpread uniform_spread(const std::vector<Eigen::Vector3d>& hull) {
  const std::size_t n = hull.size();
  UniformSpread s;
  for (const auto& p : hull) s.mean += p;
  s.mean /= static_cast<double>(n);
  for (const auto& p : hull) {
    s.cov += (p - s.mean) * (p - s.mean).transpose();
    s.size2 = std::max(s.size2, (p - s.mean).squaredNorm());
  }
  s.cov /= static_cast<double>(n);
  return s;
}

// Orthonormal basis (columns) of the hull's affine span: the principal axes
// of the uniform covariance that are not flat.
Eigen::MatrixXd affine_basis(const UniformSpread& spread, double flat2) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es0(spread.cov);
  std::vector<int> kept0;
  for (int k = 0; k < 3; ++k)
    if (spread.size2 > 0 && es0.eigenvalues()(k) > flat2) kept0.push_back(k);
  Eigen::MatrixXd basis(3, static_cast<Eigen::Index>(kept0.size()));
  for (std::size_t j = 0; j < kept0.size(); ++j)
    basis.col(static_cast<Eigen::Index>(j)) = es0.eigenvectors().col(kept0[j]);
  return basis;
}

double sin_half_angle(const Pose& a, const Pose& b) {
  // |vec(q_a^* q_b)| = sin(theta / 2), accurate for small angles (unlike acos).
  const Eigen::Quaterniond r = a.rotation.conjugate() * b.rotation;
  return std::min(1.0, r.vec().norm());
}

}  // namespace

DispMetric::DispMetric(const TriangleMesh& robot) : DispMetric(convex_hull_vertices(referenced_vertices(robot)), {}) {}

DispMetric DispMetric::from_points(const std::vector<Eigen::Vector3d>& points) {
  return DispMetric(convex_hull_vertices(points), {});
}

DispMetric DispMetric::scaled(double factor) const {
  if (!(factor > 0) || !std::isfinite(factor))
    throw InputError("DISP metric: scale factor must be positive and finite, got " + std::to_string(factor));
  std::vector<Eigen::Vector3d> hull = hull_;
  for (Eigen::Vector3d& v : hull) v *= factor;
  return DispMetric(std::move(hull), weights_);
}

DispMetric::DispMetric(std::vector<Eigen::Vector3d> hull, std::vector<double> weights)
    : hull_(std::move(hull)), weights_(std::move(weights)) {
  if (hull_.empty()) throw InputError("DISP metric: the robot has no vertices");
  build_clusters();
  fit_embedding();
}

void DispMetric::build_clusters() {
  const std::size_t n = hull_.size();
  xs_.resize(n);
  ys_.resize(n);
  zs_.resize(n);
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) {
    order[i] = i;
    radius_ = std::max(radius_, hull_[i].norm());
  }
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  split_clusters(hull_, order, 0, n, runs);
  for (std::size_t k = 0; k < n; ++k) {
    xs_[k] = hull_[order[k]].x();
    ys_[k] = hull_[order[k]].y();
    zs_[k] = hull_[order[k]].z();
  }
  for (const auto& [begin, end] : runs) {
    Cluster c;
    c.begin = begin;
    c.end = end;
    for (std::size_t k = begin; k < end; ++k) c.centre += hull_[order[k]];
    c.centre /= static_cast<double>(end - begin);
    for (std::size_t k = begin; k < end; ++k) c.radius = std::max(c.radius, (hull_[order[k]] - c.centre).norm());
    c.radius = c.radius * (1 + 1e-12) + 1e-300;  // rounding of the norms
    clusters_.push_back(c);
  }
}

void DispMetric::fit_embedding() {
  // Affine span of the hull (uniform covariance), then the D-optimal weights in it.
  const UniformSpread spread = uniform_spread(hull_);
  const double flat2 = kFlatRatio * kFlatRatio * spread.size2;
  if (weights_.size() != hull_.size())  // not given (scaled() gives its source's)
    weights_ = d_optimal_weights(hull_, spread.mean, affine_basis(spread, flat2));
  fit_principal_axes(flat2);
  distortion_ = distortion_factor(flat2);
}

void DispMetric::fit_principal_axes(double flat2) {
  const std::size_t n = hull_.size();
  const std::vector<double>& w = weights_;
  center_.setZero();
  for (std::size_t i = 0; i < n; ++i) center_ += w[i] * hull_[i];
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) c += w[i] * (hull_[i] - center_) * (hull_[i] - center_).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
  axes_ = es.eigenvectors();
  slack_ = 0;
  for (int k = 0; k < 3; ++k) {
    const double lambda = std::max(0.0, es.eigenvalues()(k));
    scales_(k) = std::sqrt(lambda);
    double max_abs = 0;
    for (const auto& p : hull_) max_abs = std::max(max_abs, std::abs((p - center_).dot(axes_.col(k))));
    if (!(lambda > flat2)) slack_ += 2 * max_abs;  // |R_a a_k - R_b a_k| <= 2
  }
}

double DispMetric::distortion_factor(double flat2) const {
  double kappa2 = 1;
  for (const auto& p : hull_) {
    double m2 = 1;
    for (int k = 0; k < 3; ++k) {
      const double lambda = scales_(k) * scales_(k);
      if (lambda > flat2) {
        const double u = (p - center_).dot(axes_.col(k));
        m2 += u * u / lambda;
      }
    }
    kappa2 = std::max(kappa2, m2);
  }
  return std::sqrt(kappa2) * (1 + 1e-9);  // rounding in the Cauchy-Schwarz factor
}

double DispMetric::max_displacement_sq(const Pose& a, const Pose& b, double cap2) const {
  const Eigen::Matrix3d m = a.rotation.toRotationMatrix() - b.rotation.toRotationMatrix();
  const Eigen::Vector3d dt = a.translation - b.translation;
  const double* xs = xs_.data();
  const double* ys = ys_.data();
  const double* zs = zs_.data();
  auto cluster_max = [&](const Cluster& c) {
    double best = 0;
    // No early exit inside: the loop vectorizes.
    for (std::size_t i = c.begin; i < c.end; ++i) best = std::max(best, displacement_sq(m, dt, xs[i], ys[i], zs[i]));
    return best;
  };
  // One cluster (hulls of at most kClusterSize vertices): no bound can skip it.
  if (clusters_.size() == 1) return cluster_max(clusters_[0]);
  // Every vertex p of a cluster moves by |m p + dt| <= |m c + dt| + |m|_F r.
  // A computed displacement may exceed its true value by rounding, at most
  // `slack` (far below 1e-12 of the terms' sizes): a cluster is skipped only
  // when its bound plus slack stays below the largest computed so far, so
  // the result is the maximum over all vertices, bit for bit.
  const double spin = m.norm() * (1 + 1e-12);
  const double slack = 1e-12 * (spin * radius_ + dt.norm()) + 1e-300;
  auto bound = [&](const Cluster& c) { return ((m * c.centre + dt).norm() + spin * c.radius) * (1 + 1e-12) + slack; };
  // Bounds of the first kStored clusters are kept for the second pass (on
  // the stack: no allocation per call); those of any others are recomputed.
  constexpr std::size_t kStored = 128;
  double stored[kStored];
  // The cluster of the largest bound first: it most often holds the maximum.
  std::size_t first = 0;
  double first_bound = -1;
  for (std::size_t k = 0; k < clusters_.size(); ++k) {
    const double b = bound(clusters_[k]);
    if (k < kStored) stored[k] = b;
    if (b > first_bound) {
      first = k;
      first_bound = b;
    }
  }
  double best = cluster_max(clusters_[first]);
  if (best > cap2) return best;
  for (std::size_t k = 0; k < clusters_.size(); ++k) {
    if (k == first) continue;
    const double b = k < kStored ? stored[k] : bound(clusters_[k]);
    if (b * b < best) continue;
    best = std::max(best, cluster_max(clusters_[k]));
    if (best > cap2) return best;
  }
  return best;
}

double DispMetric::distance(const Pose& a, const Pose& b) const {
  return std::sqrt(max_displacement_sq(a, b, std::numeric_limits<double>::infinity()));
}

double DispMetric::distance_capped(const Pose& a, const Pose& b, double cap) const {
  // Exit only when a vertex's displacement certainly exceeds cap after the
  // square root (the margin covers rounding of cap * cap).
  const double cap2 = std::isinf(cap) ? std::numeric_limits<double>::infinity() : cap * cap * (1 + 1e-14);
  const double sq = max_displacement_sq(a, b, cap2);
  if (sq > cap2) return std::max(std::sqrt(sq), std::nextafter(cap, std::numeric_limits<double>::infinity()));
  return std::sqrt(sq);
}

double DispMetric::rms(const Eigen::Matrix3d& m, const Eigen::Vector3d& dt) const {
  const Eigen::Vector3d dc = m * center_ + dt;
  double e2 = dc.squaredNorm();
  for (int k = 0; k < 3; ++k) e2 += scales_(k) * scales_(k) * (m * axes_.col(k)).squaredNorm();
  return std::sqrt(e2);
}

double DispMetric::upper_bound(const Pose& a, const Pose& b) const {
  const Eigen::Vector3d dt = a.translation - b.translation;
  const double dtn = dt.norm();
  const double analytic = dtn + 2 * sin_half_angle(a, b) * radius_;
  const Eigen::Matrix3d m = a.rotation.toRotationMatrix() - b.rotation.toRotationMatrix();
  const double embedded = distortion_ * rms(m, dt) + slack_;
  return std::min(analytic, embedded) * (1 + kRelMargin) + kRelMargin * (radius_ + dtn);
}

double DispMetric::lower_bound(const Pose& a, const Pose& b) const {
  const Eigen::Vector3d dt = a.translation - b.translation;
  const Eigen::Matrix3d m = a.rotation.toRotationMatrix() - b.rotation.toRotationMatrix();
  const double e = rms(m, dt);
  return std::max(0.0, e * (1 - kRelMargin) - kRelMargin * (radius_ + dt.norm()));
}

DispMetric::Embedding DispMetric::embed(const Pose& q) const {
  const Eigen::Matrix3d r = q.rotation.toRotationMatrix();
  const Eigen::Vector3d c = r * center_ + q.translation;
  Embedding e{};
  e[0] = c.x();
  e[1] = c.y();
  e[2] = c.z();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d v = scales_(k) * (r * axes_.col(k));
    e[static_cast<std::size_t>(3 + 3 * k)] = v.x();
    e[static_cast<std::size_t>(4 + 3 * k)] = v.y();
    e[static_cast<std::size_t>(5 + 3 * k)] = v.z();
  }
  return e;
}

std::vector<Eigen::Vector3d> DispMetric::anchors(std::size_t count) const {
  std::vector<Eigen::Vector3d> out;
  if (count == 0) return out;
  std::vector<double> gap(hull_.size());
  for (std::size_t i = 0; i < hull_.size(); ++i) gap[i] = (hull_[i] - center_).squaredNorm();
  while (out.size() < std::min(count, hull_.size())) {
    // The vertex farthest from the chosen set (from the centre for the first).
    const std::size_t j = static_cast<std::size_t>(std::max_element(gap.begin(), gap.end()) - gap.begin());
    if (!out.empty() && !(gap[j] > 0)) break;  // every vertex chosen
    out.push_back(hull_[j]);
    for (std::size_t i = 0; i < hull_.size(); ++i) {
      const double d = (hull_[i] - hull_[j]).squaredNorm();
      gap[i] = out.size() == 1 ? d : std::min(gap[i], d);
    }
    gap[j] = 0;
  }
  return out;
}

double disp_brute_force(const std::vector<Eigen::Vector3d>& points, const Pose& a, const Pose& b) {
  double best = 0;
  for (const auto& p : points) best = std::max(best, (a.apply(p) - b.apply(p)).squaredNorm());
  return std::sqrt(best);
}

}  // namespace rrrt::geometry

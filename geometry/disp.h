#pragma once
// The DISP metric: the maximum displacement of any robot point between two poses.
#include "geometry/mesh.h"
#include "geometry/pose.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace rrrt::geometry {

/// DISP(a, b) = max over robot points p of |a(p) - b(p)| (scene units).
///
/// The function p -> |(R_a - R_b) p + (t_a - t_b)| is convex, so its maximum
/// over the robot (a subset of its convex hull) is attained at a hull vertex.
/// A DispMetric keeps the hull vertices of the robot (body frame, computed
/// once with exact predicates, see convex_hull_vertices) and evaluates DISP
/// over exactly that vertex set: no sampling, no approximation beyond the
/// double rounding of |(R_a - R_b) p + dt| (absolute error of order
/// 1e-16 (r_max + |dt|)).
///
/// It is a metric on SE(3) when the hull is not contained in a line (three
/// non-collinear points fix a rigid motion); for a segment-shaped or
/// point-shaped robot it is a pseudo-metric (rotations about the segment do
/// not move it).
///
/// Besides the exact value it gives cheap bounds (for pruning in nearest
/// neighbour search and in the retraction) and a 12-D Euclidean embedding
/// whose distances are lower bounds of DISP (see embed()).
///
/// Rotations must be unit quaternions (as Pose builds them).
class DispMetric {
 public:
  /// 12 coordinates per pose; see embed().
  using Embedding = std::array<double, 12>;

  /// From the robot mesh in its body frame: the hull of the vertices that
  /// triangles reference (of all vertices if there are no triangles).
  /// Throws InputError when there is no vertex at all or a coordinate is not
  /// finite.
  explicit DispMetric(const TriangleMesh& robot);

  /// From a point set in the body frame (same rules as above).
  static DispMetric from_points(const std::vector<Eigen::Vector3d>& points);

  /// DISP of the robot scaled by `factor` (> 0) about its body origin: the
  /// hull vertices scaled, the embedding's D-optimal weights kept (they do
  /// not change with scale), the embedding's bounds computed afresh from the
  /// scaled vertices. O(hull size): no hull or design is computed again.
  DispMetric scaled(double factor) const;

  /// Exact DISP over the hull vertex set. Symmetric; 0 for a == b. The
  /// maximum of every vertex's displacement, each computed alike, so the
  /// same bits whatever the order; clusters of vertices whose bound (their
  /// centre's displacement plus their radius times |R_a - R_b|, with a
  /// margin for rounding) cannot reach the largest found are skipped.
  double distance(const Pose& a, const Pose& b) const;

  /// The same value as distance() when that value is <= cap (bit for bit);
  /// otherwise some value > cap (it stops at the first cluster whose
  /// largest displacement exceeds cap). For nearest-neighbour search.
  double distance_capped(const Pose& a, const Pose& b, double cap) const;

  /// Upper bound, the smaller of:
  ///   (1) |t_a - t_b| + 2 sin(theta/2) r_max, theta the angle of the relative
  ///       rotation, r_max = radius(). Proof: for a robot point p,
  ///       |a(p) - b(p)| <= |t_a - t_b| + |(R_a - R_b) p|, and
  ///       |(R_a - R_b) p| = |(R_b^T R_a - I) p| <= 2 sin(theta/2) |p|
  ///       (a rotation by theta moves a point at distance rho from its axis
  ///       along a chord of length 2 sin(theta/2) rho <= 2 sin(theta/2) |p|);
  ///   (2) embedding_distortion() * lower_bound-style RMS distance (see embed()).
  /// Inflated by a relative 1e-12 plus an absolute 1e-12 (r_max + |dt|) so
  /// that it is never below the computed distance() despite rounding.
  double upper_bound(const Pose& a, const Pose& b) const;

  /// Lower bound: the weighted root-mean-square displacement of the hull
  /// vertices, E(a, b) = sqrt(sum_i w_i |a(p_i) - b(p_i)|^2) with weights
  /// w_i >= 0 summing to 1. Proof: a weighted mean of squares is at most
  /// their maximum, so E <= max_i |a(p_i) - b(p_i)| = DISP. E >= |a(c) - b(c)|
  /// for the weighted centroid c (the cross term vanishes), so it is at least
  /// the displacement of a point inside the hull; it also grows with the
  /// rotation (see embed()). The weights are a D-optimal design of the hull
  /// vertices (minimum-volume enclosing ellipsoid), which makes
  /// DISP <= embedding_distortion() * E with a distortion close to 2.
  /// Deflated by the same rounding margin as upper_bound().
  double lower_bound(const Pose& a, const Pose& b) const;

  /// r_max: the largest distance of a hull vertex (equivalently, of any robot
  /// point) from the body-frame origin, scene units.
  double radius() const { return radius_; }

  /// The hull vertices, body frame, sorted lexicographically.
  const std::vector<Eigen::Vector3d>& hull_vertices() const { return hull_; }

  /// Euclidean embedding: phi(q) = (R c + t, s_1 R a_1, s_2 R a_2, s_3 R a_3)
  /// where c is the weighted centroid and a_k, s_k^2 the principal axes and
  /// variances of the weighted hull vertices about c (body frame). Then
  /// |phi(a) - phi(b)|_2 = E(a, b) exactly (up to rounding), so
  ///   |phi(a) - phi(b)| <= DISP(a, b) <= embedding_distortion() |phi(a) - phi(b)|
  ///                                      + embedding_slack().
  /// The coordinates carry the absolute rounding of t (1e-16 |t|); callers
  /// comparing embedded distances with DISP values must allow for it.
  Embedding embed(const Pose& q) const;

  /// kappa = max_i sqrt(1 + u_i^T C^+ u_i) over hull vertices (u_i = p_i - c,
  /// C the weighted covariance), by Cauchy-Schwarz the factor in
  /// DISP <= kappa E. About 2 for the D-optimal weights (Kiefer-Wolfowitz).
  double embedding_distortion() const { return distortion_; }
  /// Additive term of the bound above from directions in which the hull is
  /// (numerically) flat: 2 sum_k max_i |u_i . a_k| over the dropped axes.
  /// 0 for a full-dimensional hull.
  double embedding_slack() const { return slack_; }

  /// The weighted centroid c (body frame) used by embed().
  const Eigen::Vector3d& center() const { return center_; }

  /// Up to `count` hull vertices spread over the hull (body frame): the
  /// vertex farthest from center(), then repeatedly the vertex farthest from
  /// those chosen (farthest-point sampling; ties to the lexicographically
  /// first). DISP restricted to them is a lower bound that is exact for pure
  /// translations: max_k |a(p_k) - b(p_k)| <= DISP(a, b), a maximum over a
  /// subset of the same vertices. Nearest-neighbour search indexes the
  /// anchors' world positions.
  std::vector<Eigen::Vector3d> anchors(std::size_t count) const;

 private:
  /// `weights`: the embedding's design weights over `hull`; empty: computed.
  DispMetric(std::vector<Eigen::Vector3d> hull, std::vector<double> weights);
  /// radius_, the clusters and the arrays below, by cluster.
  void build_clusters();
  /// weights_ (unless given), then the embedding: center_, axes_, scales_,
  /// slack_ and distortion_.
  void fit_embedding();
  /// center_, axes_, scales_ and slack_ from weights_; axes of variance at
  /// most `flat2` count as flat.
  void fit_principal_axes(double flat2);
  /// The embedding's distortion kappa (see embedding_distortion()).
  double distortion_factor(double flat2) const;
  double rms(const Eigen::Matrix3d& m, const Eigen::Vector3d& dt) const;
  /// The largest squared displacement over the hull, or, once one exceeds
  /// `cap2`, that one.
  double max_displacement_sq(const Pose& a, const Pose& b, double cap2) const;

  /// A run of the arrays below: vertices [begin, end) within `radius` of `centre`.
  struct Cluster {
    std::size_t begin = 0, end = 0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0;
  };

  std::vector<Eigen::Vector3d> hull_;
  std::vector<double> xs_, ys_, zs_;  // hull_ as structure of arrays (vectorizable loop), by cluster
  std::vector<Cluster> clusters_;
  std::vector<double> weights_;  // the embedding's D-optimal design over hull_
  double radius_ = 0;
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes_ = Eigen::Matrix3d::Identity();  // columns a_k
  Eigen::Vector3d scales_ = Eigen::Vector3d::Zero();    // s_k = sqrt(lambda_k)
  double distortion_ = 1;
  double slack_ = 0;
};

/// Reference DISP: max over all `points` (body frame) of |a(p) - b(p)|, by
/// brute force. Equals DispMetric::distance when `points` are the robot's
/// vertices (tests check it).
double disp_brute_force(const std::vector<Eigen::Vector3d>& points, const Pose& a, const Pose& b);

}  // namespace rrrt::geometry

#include "planning/space/interpolation.h"

#include <algorithm>
#include <cmath>

namespace rrrt::planning {

namespace {

// The relative rotation q_a^* q_b on the short arc (w >= 0): unit axis (body
// frame) and half angle phi in [0, pi/2].
struct RelativeRotation {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double half_angle = 0;
};

RelativeRotation relative(const Eigen::Quaterniond& qa, const Eigen::Quaterniond& qb) {
  Eigen::Quaterniond r = qa.conjugate() * qb;
  if (r.w() < 0) r.coeffs() = -r.coeffs();
  RelativeRotation out;
  const double v = r.vec().norm();
  if (v > 0) {
    out.axis = r.vec() / v;
    out.half_angle = std::atan2(v, r.w());
  }
  return out;
}

}  // namespace

geometry::Pose interpolate(const geometry::Pose& a, const geometry::Pose& b, double s) {
  if (!(s > 0)) return a;
  if (s >= 1) return b;
  const RelativeRotation rel = relative(a.rotation, b.rotation);
  const double phi = s * rel.half_angle;
  const Eigen::Quaterniond step(std::cos(phi), std::sin(phi) * rel.axis.x(), std::sin(phi) * rel.axis.y(),
                                std::sin(phi) * rel.axis.z());
  Eigen::Quaterniond q = a.rotation * step;
  q.normalize();
  return geometry::Pose(a.translation + s * (b.translation - a.translation), q);
}

MotionRates motion_rates(const geometry::Pose& a, const geometry::Pose& b) {
  const RelativeRotation rel = relative(a.rotation, b.rotation);
  MotionRates out;
  out.translation = (b.translation - a.translation).norm();
  out.angular = 2 * rel.half_angle;
  out.axis = rel.axis;
  return out;
}

double motion_length_bound(const geometry::DispMetric& metric, const geometry::Pose& a, const geometry::Pose& b) {
  const MotionRates rates = motion_rates(a, b);
  double arm = 0;
  if (rates.angular > 0)
    for (const auto& p : metric.hull_vertices()) arm = std::max(arm, rates.axis.cross(p).norm());
  return rates.translation + rates.angular * arm;
}

}  // namespace rrrt::planning

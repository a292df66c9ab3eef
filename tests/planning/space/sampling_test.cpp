#include "planning/space/interpolation.h"
#include "planning/space/random.h"
#include "planning/space/se3_space.h"

#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace rrrt::planning;
using rrrt::geometry::Bounds3;
using rrrt::geometry::DispMetric;
using rrrt::geometry::Pose;
using V = Eigen::Vector3d;

// Pearson's chi-square statistic of counts against equal expected counts.
double chi_square(const std::vector<int>& counts, double expected) {
  double x = 0;
  for (int c : counts) x += (c - expected) * (c - expected) / expected;
  return x;
}

// Critical values at p = 0.001 (fixed seeds: a failure means a real bias).
constexpr double kChi2Crit19 = 43.82;  // 19 degrees of freedom
constexpr double kChi2Crit9 = 27.88;   // 9

std::shared_ptr<const DispMetric> unit_cube() {
  std::vector<V> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
  return std::make_shared<const DispMetric>(DispMetric::from_points(pts));
}

Bounds3 box(V lo, V hi) {
  Bounds3 b;
  b.min = lo;
  b.max = hi;
  return b;
}

TEST(Rng, SameSeedSameSequenceAndKnownFirstValues) {
  Rng a(42), b(42), c(43);
  // mt19937_64's output is fixed by the standard: the 10000th output for the
  // default seed is 9981545732273789042.
  std::mt19937_64 ref;
  std::uint64_t v = 0;
  for (int i = 0; i < 10000; ++i) v = ref();
  EXPECT_EQ(v, 9981545732273789042ull);
  for (int i = 0; i < 1000; ++i) {
    const double x = a.uniform01();
    EXPECT_EQ(x, b.uniform01());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  EXPECT_NE(a.uniform01(), c.uniform01());
  EXPECT_EQ(a.seed(), 42u);
}

TEST(Rng, UniformIntIsUnbiased) {
  Rng rng(5);
  std::vector<int> counts(20, 0);
  const int n = 200000;
  for (int i = 0; i < n; ++i) ++counts[rng.uniform_int(20)];
  EXPECT_LT(chi_square(counts, n / 20.0), kChi2Crit19);
  EXPECT_EQ(rng.uniform_int(1), 0u);
}

TEST(Rng, NormalHasUnitMoments) {
  Rng rng(6);
  double s = 0, s2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.02);
}

TEST(Sampling, PositionsAreUniformInTheBox) {
  const Se3Space space(box(V(-1, 2, 10), V(3, 2.5, 20)), unit_cube());
  Rng rng(11);
  const int n = 100000, bins = 20;
  std::vector<std::vector<int>> counts(3, std::vector<int>(bins, 0));
  for (int i = 0; i < n; ++i) {
    const Pose q = space.sample_uniform(rng);
    ASSERT_TRUE(space.satisfies_bounds(q));
    for (int k = 0; k < 3; ++k) {
      const double u = (q.translation(k) - space.bounds().min(k)) / space.bounds().extent()(k);
      ++counts[static_cast<std::size_t>(k)][std::min(bins - 1, static_cast<int>(u * bins))];
    }
  }
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(chi_square(counts[static_cast<std::size_t>(k)], n / double(bins)), kChi2Crit19) << k;
}

TEST(Sampling, RotationsAreUniformOnSO3) {
  // For Haar-uniform rotations: the image of any fixed unit vector is
  // uniform on the sphere (its z is uniform in [-1, 1]), and the rotation
  // angle has the distribution function (theta - sin theta) / pi.
  const Se3Space space(box(V(0, 0, 0), V(1, 1, 1)), unit_cube());
  Rng rng(12);
  const int n = 100000, bins = 20;
  std::vector<int> z_x(bins, 0), z_z(bins, 0), angle(bins, 0);
  std::vector<double> edges(bins + 1);
  // Angle bin edges from the inverse distribution function, by bisection.
  for (int b = 0; b <= bins; ++b) {
    double lo = 0, hi = M_PI;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((mid - std::sin(mid)) / M_PI < double(b) / bins ? lo : hi) = mid;
    }
    edges[static_cast<std::size_t>(b)] = 0.5 * (lo + hi);
  }
  for (int i = 0; i < n; ++i) {
    const Pose q = space.sample_uniform(rng);
    EXPECT_NEAR(q.rotation.norm(), 1.0, 1e-15);
    const V ex = q.rotation * V::UnitX(), ez = q.rotation * V::UnitZ();
    ++z_x[std::min(bins - 1, static_cast<int>((ex.z() + 1) / 2 * bins))];
    ++z_z[std::min(bins - 1, static_cast<int>((ez.z() + 1) / 2 * bins))];
    const double theta = Pose::rotation_angle_between(Pose(), q);
    const auto it = std::upper_bound(edges.begin(), edges.end(), theta);
    ++angle[std::min(bins - 1, std::max(0, static_cast<int>(it - edges.begin()) - 1))];
  }
  EXPECT_LT(chi_square(z_x, n / double(bins)), kChi2Crit19);
  EXPECT_LT(chi_square(z_z, n / double(bins)), kChi2Crit19);
  EXPECT_LT(chi_square(angle, n / double(bins)), kChi2Crit19);
}

TEST(Sampling, SameSeedSameSamples) {
  const Se3Space space(box(V(0, 0, 0), V(1, 1, 1)), unit_cube());
  Rng a(99), b(99);
  for (int i = 0; i < 100; ++i) {
    const Pose p = space.sample_uniform(a), q = space.sample_uniform(b);
    EXPECT_EQ(p.translation, q.translation);
    EXPECT_EQ(p.rotation.coeffs(), q.rotation.coeffs());
  }
}

TEST(Sampling, DegenerateBoundsAreRejected) {
  EXPECT_THROW(Se3Space(box(V(0, 0, 0), V(1, 0, 1)), unit_cube()), rrrt::InputError);
  EXPECT_THROW(Se3Space(box(V(0, 0, 0), V(1, -1, 1)), unit_cube()), rrrt::InputError);
  EXPECT_THROW(Se3Space(box(V(0, 0, 0), V(1, std::numeric_limits<double>::infinity(), 1)), unit_cube()),
               rrrt::InputError);
  try {
    Se3Space(box(V(0, 0, 0), V(1, 1, 0)), unit_cube());
    FAIL();
  } catch (const rrrt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("volume.min.z"), std::string::npos) << e.what();
  }
}

TEST(Interpolation, EndpointsMidpointAndShortestArc) {
  const Pose a(V(1, 2, 3), Eigen::Quaterniond(Eigen::AngleAxisd(0.2, V::UnitZ())));
  const Pose b(V(5, 2, -1), Eigen::Quaterniond(Eigen::AngleAxisd(1.4, V::UnitZ())));
  const Pose a0 = interpolate(a, b, 0), b1 = interpolate(a, b, 1);
  EXPECT_EQ(a0.translation, a.translation);
  EXPECT_EQ(b1.rotation.coeffs(), b.rotation.coeffs());
  const Pose m = interpolate(a, b, 0.5);
  EXPECT_NEAR((m.translation - V(3, 2, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.rotation.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(0.8, V::UnitZ()))), 0.0, 1e-12);
  // -q is the same rotation: interpolation takes the short way regardless.
  Pose bneg = b;
  bneg.rotation.coeffs() = -b.rotation.coeffs();
  const Pose m2 = interpolate(a, bneg, 0.5);
  EXPECT_NEAR(m2.rotation.angularDistance(m.rotation), 0.0, 1e-12);
  // 350 degrees apart one way is 10 degrees the other way.
  const Pose c(V::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI + 0.05, V::UnitX())));
  const Pose d(V::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI - 0.05, V::UnitX())));
  EXPECT_NEAR(Pose::rotation_angle_between(interpolate(c, d, 0.5), c), 0.05, 1e-12);
  // Clamped outside [0, 1].
  EXPECT_EQ(interpolate(a, b, -1).translation, a.translation);
  EXPECT_EQ(interpolate(a, b, 2).translation, b.translation);
}

TEST(Interpolation, ConstantAngularSpeedAndLengthBound) {
  Rng rng(4);
  const auto metric = unit_cube();
  for (int i = 0; i < 200; ++i) {
    const Pose a(V(rng.normal(), rng.normal(), rng.normal()), rng.uniform_rotation());
    const Pose b(V(rng.normal(), rng.normal(), rng.normal()), rng.uniform_rotation());
    const double total = Pose::rotation_angle_between(a, b);
    const double s = rng.uniform01();
    EXPECT_NEAR(Pose::rotation_angle_between(a, interpolate(a, b, s)), s * total, 1e-9);
    // No robot point moves farther than the bound times the parameter step,
    // and DISP between the ends never exceeds the bound.
    const double bound = motion_length_bound(*metric, a, b);
    EXPECT_LE(metric->distance(a, b), bound * (1 + 1e-12));
    const int n = 64;
    for (int k = 0; k < n; ++k) {
      const Pose p = interpolate(a, b, double(k) / n), q = interpolate(a, b, double(k + 1) / n);
      EXPECT_LE(metric->distance(p, q), bound / n * (1 + 1e-9));
    }
  }
}

}  // namespace

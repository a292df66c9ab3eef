#pragma once
// Seeded random numbers with conversions we define ourselves, so that the same
// seed gives the same numbers with every standard library.
#include <Eigen/Geometry>

#include <cstdint>
#include <random>

namespace rrrt::planning {

/// A seeded random number generator for planners.
///
/// The engine is std::mt19937_64, whose output sequence the C++ standard fixes
/// bit for bit. The std:: distributions are not fixed by the standard (their
/// algorithms are the library's choice), so every conversion here is our own:
/// uniform01() takes the top 53 bits, uniform_int() rejects to stay unbiased,
/// normal() is Box-Muller. Same seed, same sequence, on every standard library;
/// results that go through std::sin/cos/log/sqrt (rotations, normals) are
/// identical wherever libm is (glibc is correctly rounded for these in
/// practice, not by guarantee).
///
/// Not thread safe: one Rng per planner (per thread).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : seed_(seed), engine_(seed) {}

  std::uint64_t seed() const { return seed_; }
  /// The raw 64-bit output.
  std::uint64_t next_u64() { return engine_(); }
  /// Uniform in [0, 1): the top 53 bits of one output times 2^-53.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi) (lo + (hi - lo) u; hi itself is reached only by rounding).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [0, n), n >= 1, unbiased (rejection of the top residue).
  std::uint64_t uniform_int(std::uint64_t n);
  /// Standard normal (Box-Muller; the second value is cached).
  double normal();
  /// Uniform random rotation (Haar measure on SO(3)) by Shoemake's method:
  /// three uniforms give a unit quaternion uniform on S^3.
  Eigen::Quaterniond uniform_rotation();
  /// True with probability p.
  bool bernoulli(double p) { return uniform01() < p; }

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace rrrt::planning

#include "planning/space/random.h"

#include <cmath>
#include <limits>

namespace rrrt::planning {

std::uint64_t Rng::uniform_int(std::uint64_t n) {
  if (n <= 1) return 0;
  // Accept x below the largest multiple of n that fits in 2^64 values.
  const std::uint64_t residue = (std::numeric_limits<std::uint64_t>::max() % n + 1) % n;  // 2^64 mod n
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - residue;        // accept x <= limit
  for (;;) {
    const std::uint64_t x = engine_();
    if (residue == 0 || x <= limit) return x % n;
  }
}

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // 1 - u in (0, 1]: log is finite.
  const double u1 = 1.0 - uniform01();
  const double u2 = uniform01();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * M_PI * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

Eigen::Quaterniond Rng::uniform_rotation() {
  const double u1 = uniform01(), u2 = uniform01(), u3 = uniform01();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * M_PI * u2, t3 = 2.0 * M_PI * u3;
  // Eigen's constructor order is (w, x, y, z).
  Eigen::Quaterniond q(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3));
  q.normalize();
  return q;
}

}  // namespace rrrt::planning

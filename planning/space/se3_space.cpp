#include "planning/space/se3_space.h"

#include "geometry/input_error.h"
#include "planning/space/interpolation.h"

#include <cmath>
#include <sstream>

namespace rrrt::planning {

Se3Space::Se3Space(const geometry::Bounds3& bounds, std::shared_ptr<const geometry::DispMetric> metric)
    : bounds_(bounds), metric_(std::move(metric)) {
  if (!metric_) throw InputError("SE(3) space: no DISP metric given");
  const char* axes = "xyz";
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(bounds_.min(k)) || !std::isfinite(bounds_.max(k))) {
      std::ostringstream s;
      s << "position bounds: volume.min." << axes[k] << " / volume.max." << axes[k] << " must be finite";
      throw InputError(s.str());
    }
    if (!(bounds_.min(k) < bounds_.max(k))) {
      std::ostringstream s;
      s.precision(17);
      s << "degenerate position bounds: volume.min." << axes[k] << " = " << bounds_.min(k)
        << " is not below volume.max." << axes[k] << " = " << bounds_.max(k) << " (expected min < max on every axis)";
      throw InputError(s.str());
    }
  }
}

geometry::Pose sample_uniform_pose(Rng& rng, const geometry::Bounds3& bounds) {
  geometry::Pose q;
  for (int k = 0; k < 3; ++k) q.translation(k) = rng.uniform(bounds.min(k), bounds.max(k));
  // Rounding can put lo + (hi - lo) u on hi or a hair above it: clamp.
  q.translation = q.translation.cwiseMax(bounds.min).cwiseMin(bounds.max);
  q.rotation = rng.uniform_rotation();
  return q;
}

std::vector<geometry::Pose> sample_uniform_poses(const geometry::Bounds3& bounds, std::size_t count,
                                                 std::uint64_t seed) {
  Rng rng(seed);
  std::vector<geometry::Pose> poses;
  poses.reserve(count);
  for (std::size_t i = 0; i < count; ++i) poses.push_back(sample_uniform_pose(rng, bounds));
  return poses;
}

geometry::Pose Se3Space::sample_uniform(Rng& rng) const { return sample_uniform_pose(rng, bounds_); }

geometry::Pose Se3Space::interpolate(const geometry::Pose& a, const geometry::Pose& b, double s) const {
  return planning::interpolate(a, b, s);
}

}  // namespace rrrt::planning

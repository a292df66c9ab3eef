#include "planning/se3_space.h"

#include "geometry/input_error.h"
#include "planning/interpolation.h"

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
      s << "degenerate position bounds: volume.min." << axes[k] << " = " << bounds_.min(k) << " is not below volume.max."
        << axes[k] << " = " << bounds_.max(k) << " (expected min < max on every axis)";
      throw InputError(s.str());
    }
  }
}

geometry::Pose Se3Space::sample_uniform(Rng& rng) const {
  geometry::Pose q;
  for (int k = 0; k < 3; ++k) q.translation(k) = rng.uniform(bounds_.min(k), bounds_.max(k));
  // Rounding can put lo + (hi - lo) u on hi or a hair above it: clamp.
  q.translation = q.translation.cwiseMax(bounds_.min).cwiseMin(bounds_.max);
  q.rotation = rng.uniform_rotation();
  return q;
}

geometry::Pose Se3Space::interpolate(const geometry::Pose& a, const geometry::Pose& b, double s) const {
  return planning::interpolate(a, b, s);
}

}  // namespace rrrt::planning

#pragma once
// The configuration space of a rigid body: SE(3) with position bounds, DISP distance.
#include "geometry/disp.h"
#include "geometry/mesh.h"
#include "geometry/pose.h"
#include "planning/space/random.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace rrrt::planning {

/// A pose with its position uniform in `bounds` (each coordinate uniform in
/// [min, max), clamped into the closed box against rounding) and its rotation
/// uniform on SO(3) (Shoemake). Draws six uniforms: x, y, z, then three for
/// the rotation, in that order (part of the seed contract). No check of the
/// bounds: Se3Space's constructor does that.
geometry::Pose sample_uniform_pose(Rng& rng, const geometry::Bounds3& bounds);

/// `count` poses of sample_uniform_pose from one Rng(seed), in order: the
/// pose sets of `rrrt validate`, the Python module's random_poses() and the
/// batch micro-benchmark (same seed, same poses).
std::vector<geometry::Pose> sample_uniform_poses(const geometry::Bounds3& bounds, std::size_t count,
                                                 std::uint64_t seed);

/// SE(3) = R^3 x SO(3) for one rigid robot: the position of the robot's
/// body-frame origin lies in an axis-aligned box (the problem's volume.min/max,
/// world frame, closed), the rotation is free. The distance is DISP over the
/// robot's hull (scene units), the straight motion is interpolate().
class Se3Space {
 public:
  /// Throws InputError when a bound is not finite or the box is degenerate
  /// (min >= max on some axis: a zero-volume box cannot be sampled uniformly).
  Se3Space(const geometry::Bounds3& bounds, std::shared_ptr<const geometry::DispMetric> metric);

  const geometry::Bounds3& bounds() const { return bounds_; }
  const geometry::DispMetric& metric() const { return *metric_; }
  const std::shared_ptr<const geometry::DispMetric>& metric_ptr() const { return metric_; }

  /// Position inside the closed box (the rotation is always valid).
  bool satisfies_bounds(const geometry::Pose& q) const { return bounds_.contains(q.translation); }
  /// Position uniform in the box (each coordinate uniform in [min, max)),
  /// rotation uniform on SO(3) (Shoemake). Draws six uniforms: x, y, z, then
  /// three for the rotation, in that order (part of the seed contract).
  geometry::Pose sample_uniform(Rng& rng) const;
  /// DISP(a, b), scene units.
  double distance(const geometry::Pose& a, const geometry::Pose& b) const { return metric_->distance(a, b); }
  /// The straight motion (see planning/space/interpolation.h).
  geometry::Pose interpolate(const geometry::Pose& a, const geometry::Pose& b, double s) const;
  /// Largest side of the position box (OMPL scales its default motion check
  /// resolution by the space's maximum extent).
  double max_extent() const { return bounds_.extent().maxCoeff(); }

 private:
  geometry::Bounds3 bounds_;
  std::shared_ptr<const geometry::DispMetric> metric_;
};

}  // namespace rrrt::planning

#pragma once
// The discrete check of a path (`rrrt check --path`, the Python module's
// check_path): every pose, and poses along every motion at a given
// robot-point resolution, each by one collision query. Not a proof: see
// planning/certification/path_certification.h for that.
#include "geometry/collision_backend.h"
#include "geometry/mesh.h"
#include "geometry/pose.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace rrrt::planning {

/// The pose at t in [0, 1] between a and b: translation linear, rotation by
/// Eigen's slerp (normalized). The motion `rrrt check --path` and
/// `rrrt validate` step along (the planners use planning::interpolate).
geometry::Pose slerp_interpolate(const geometry::Pose& a, const geometry::Pose& b, double t);

/// A collision answer counts as a collision when it is one or is undecided
/// (never reported as free).
bool counts_as_collision(const geometry::CollisionResult& result);

/// "free", "undecided (counted as in collision)", "in collision (robot
/// triangle R, obstacle O triangle T)" or the containment wording: how
/// `rrrt check` reports one answer.
std::string describe_collision(const geometry::CollisionResult& result);

/// Largest distance of a robot vertex from its body origin (scene units).
double robot_radius(const geometry::TriangleMesh& robot);

/// The default resolution of the discrete check: 1% of the volume's
/// diagonal (1 for a zero-size volume), scene units.
double default_check_resolution(const geometry::Bounds3& bounds);

/// Equal steps for the motion a -> b so that no robot point within `radius`
/// of the body origin moves more than `resolution` between consecutive
/// poses: ceil((|dt| + theta radius) / resolution), at least 1.
long long check_steps(const geometry::Pose& a, const geometry::Pose& b, double radius, double resolution);

/// What the discrete check found.
struct DiscretePathCheck {
  struct PoseHit {
    std::size_t index = 0;             ///< the path pose
    geometry::CollisionResult result;  ///< its (colliding or undecided) answer
  };
  struct SegmentHit {
    std::size_t segment = 0;  ///< path[segment] -> path[segment + 1]
    double t = 0;             ///< the first colliding step's parameter
    geometry::CollisionResult result;
  };
  std::size_t poses = 0;
  std::size_t segments = 0;    ///< poses - 1
  double resolution = 0;       ///< scene units, as used
  long long interpolated = 0;  ///< interpolated poses checked (each segment stops at its first hit)
  std::vector<PoseHit> colliding_poses;
  std::vector<SegmentHit> colliding_segments;  ///< at most one hit per segment
  std::vector<std::size_t> out_of_bounds;      ///< path poses whose position lies outside `bounds`
  bool free() const { return colliding_poses.empty() && colliding_segments.empty(); }
};

/// Checks every pose of `path` (at least 1) and `check_steps` - 1 poses
/// inside every segment with `backend`'s collision query, stopping each
/// segment at its first collision. `bounds` only fills out_of_bounds (the
/// volume is a box, so interpolated positions are inside when both ends
/// are). `progress` (may be empty) is called with (segment, segments)
/// before each segment. `resolution` > 0, scene units.
DiscretePathCheck check_path_discrete(const geometry::CollisionBackend& backend, const geometry::Bounds3& bounds,
                                      const std::vector<geometry::Pose>& path, double radius, double resolution,
                                      const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace rrrt::planning

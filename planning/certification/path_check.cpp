#include "planning/certification/path_check.h"

#include <algorithm>
#include <cmath>

namespace rrrt::planning {

geometry::Pose slerp_interpolate(const geometry::Pose& a, const geometry::Pose& b, double t) {
  return geometry::Pose(a.translation + t * (b.translation - a.translation),
                        a.rotation.slerp(t, b.rotation).normalized());
}

bool counts_as_collision(const geometry::CollisionResult& r) {
  return r.in_collision || r.status == geometry::QueryStatus::Undecided;
}

std::string describe_collision(const geometry::CollisionResult& r) {
  if (r.status == geometry::QueryStatus::Undecided) return "undecided (counted as in collision)";
  if (!r.in_collision) return "free";
  if (r.by_containment)
    return "in collision (contained: the robot and obstacle " + std::to_string(r.containing_obstacle) +
           " are one inside the other, no surface contact)";
  if (r.pairs.empty()) return "in collision";
  const auto& p = r.pairs.front();
  return "in collision (robot triangle " + std::to_string(p.robot_triangle) + ", obstacle " +
         std::to_string(p.obstacle) + " triangle " + std::to_string(p.obstacle_triangle) + ")";
}

double robot_radius(const geometry::TriangleMesh& robot) {
  double radius = 0;
  for (const auto& v : robot.vertices) radius = std::max(radius, v.norm());
  return radius;
}

double default_check_resolution(const geometry::Bounds3& bounds) {
  const double diagonal = bounds.extent().norm();
  return diagonal > 0 ? 0.01 * diagonal : 1.0;
}

// A step moves a point at radius r by at most |dt|/n + 2 sin(theta/(2n)) r
// <= (|dt| + theta r)/n (translation linear, rotation by slerp).
long long check_steps(const geometry::Pose& a, const geometry::Pose& b, double radius, double resolution) {
  const double bound = (b.translation - a.translation).norm() + geometry::Pose::rotation_angle_between(a, b) * radius;
  return std::max(1LL, static_cast<long long>(std::ceil(bound / resolution)));
}

DiscretePathCheck check_path_discrete(const geometry::CollisionBackend& backend, const geometry::Bounds3& bounds,
                                      const std::vector<geometry::Pose>& path, double radius, double resolution,
                                      const std::function<void(std::size_t, std::size_t)>& progress) {
  DiscretePathCheck out;
  out.poses = path.size();
  out.segments = path.empty() ? 0 : path.size() - 1;
  out.resolution = resolution;
  const auto check = [&backend](const geometry::Pose& pose) {
    geometry::CollisionResult result;
    backend.collide(pose, geometry::CollisionRequest{}, result);
    return result;
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!bounds.contains(path[i].translation)) out.out_of_bounds.push_back(i);
    geometry::CollisionResult r = check(path[i]);
    if (counts_as_collision(r)) out.colliding_poses.push_back({i, std::move(r)});
  }
  for (std::size_t i = 0; i < out.segments; ++i) {
    if (progress) progress(i, out.segments);
    const long long n = check_steps(path[i], path[i + 1], radius, resolution);
    for (long long k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      geometry::CollisionResult r = check(slerp_interpolate(path[i], path[i + 1], t));
      ++out.interpolated;
      if (counts_as_collision(r)) {
        out.colliding_segments.push_back({i, t, std::move(r)});
        break;
      }
    }
  }
  return out;
}

}  // namespace rrrt::planning

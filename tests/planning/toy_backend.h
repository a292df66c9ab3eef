#pragma once
// A tiny analytic collision backend for planning tests: the robot is a ball
// of radius r about its body origin, obstacles are axis-aligned boxes.
// Exact up to double rounding of point-box distances; enough to test the
// planners' logic without the CGAL backend. The robot mesh handed to the
// DISP metric is a cube of half-size r (it contains the ball, so motion
// bounds stay conservative).
#include "geometry/collision_backend.h"
#include "geometry/disp.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace rrrt::test {

struct Box {
  Eigen::Vector3d lo, hi;
};

class ToyBackend : public geometry::CollisionBackend {
 public:
  ToyBackend(double radius, std::vector<Box> boxes) : r_(radius), boxes_(std::move(boxes)) {}

  std::string name() const override { return "toy"; }
  geometry::Capabilities capabilities() const override {
    geometry::Capabilities c;
    c.exact = true;
    c.distance = with_distance_;
    c.clearance = with_distance_;
    return c;
  }
  void collide(const geometry::Pose& pose, const geometry::CollisionRequest&,
               geometry::CollisionResult& result) const override {
    ++counters_.collision_queries;
    result.clear();
    for (std::size_t i = 0; i < boxes_.size(); ++i)
      if (box_distance(pose.translation, boxes_[i]) <= r_) {  // touching is collision
        result.in_collision = true;
        geometry::TrianglePair p;
        p.obstacle = static_cast<int>(i);
        p.obstacle_triangle = 0;
        p.robot_triangle = 0;
        result.pairs.push_back(p);
        return;
      }
  }
  void distance(const geometry::Pose& pose, const geometry::DistanceRequest&,
                geometry::DistanceResult& result) const override {
    if (!with_distance_) CollisionBackend::distance(pose, {}, result);
    ++counters_.distance_queries;
    result = geometry::DistanceResult{};
    double d = std::numeric_limits<double>::infinity();
    for (const auto& b : boxes_) d = std::min(d, box_distance(pose.translation, b) - r_);
    result.distance = std::max(0.0, d);
  }
  // Every point of the ball is within r of the axis: it moves at most
  // translation + |sweep| + angular * r.
  void clearance(const geometry::Pose& pose, const geometry::ClearanceRequest& request,
                 geometry::ClearanceResult& result) const override {
    if (!with_distance_) CollisionBackend::clearance(pose, request, result);
    ++counters_.clearance_queries;
    result = geometry::ClearanceResult{};
    double d = std::numeric_limits<double>::infinity();
    for (const auto& b : boxes_) d = std::min(d, box_distance(pose.translation, b) - r_);
    const double need = request.translation + request.sweep.norm() + request.angular * r_;
    result.in_collision = !(d > 0);
    result.clear = !result.in_collision && d * (1 - 1e-9) > need;
    result.reach = result.clear ? (need > 0 ? d * (1 - 1e-9) / need : std::numeric_limits<double>::infinity()) : 0;
    result.pair_distance = std::max(0.0, d);
  }
  void set_distance_supported(bool on) { with_distance_ = on; }

  /// The DISP metric of the robot: a cube of half-size r.
  std::shared_ptr<const geometry::DispMetric> metric() const {
    std::vector<Eigen::Vector3d> c;
    for (int i = 0; i < 8; ++i) c.emplace_back(i & 1 ? r_ : -r_, i & 2 ? r_ : -r_, i & 4 ? r_ : -r_);
    return std::make_shared<const geometry::DispMetric>(geometry::DispMetric::from_points(c));
  }

  static double box_distance(const Eigen::Vector3d& p, const Box& b) {
    const Eigen::Vector3d q = p.cwiseMax(b.lo).cwiseMin(b.hi);
    return (p - q).norm();
  }

 private:
  double r_;
  std::vector<Box> boxes_;
  bool with_distance_ = true;
};

}  // namespace rrrt::test

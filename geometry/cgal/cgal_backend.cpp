#include "geometry/cgal/cgal_backend.h"

#include "geometry/cgal/exact_collision.h"
#include "geometry/cgal/exact_proximity.h"
#include "geometry/cgal/proximity_scene.h"
#include "geometry/cgal/exact_scene.h"

#include <chrono>

namespace rrrt::geometry {

CgalBackend::CgalBackend(const Scene& scene)
    : scene_(cgal::ExactScene::build(scene)), proximity_(cgal::ProximityScene::build(*scene_)) {}

CgalBackend::~CgalBackend() = default;

Capabilities CgalBackend::capabilities() const {
  Capabilities caps;
  caps.exact = true;
  caps.containment = true;
  caps.distance = true;
  caps.contacts = true;
  caps.clearance = true;
  return caps;
}

void CgalBackend::collide(const Pose& robot_pose, const CollisionRequest& request, CollisionResult& result) const {
  const auto start = std::chrono::steady_clock::now();
  const cgal::RigidMap map = cgal::RigidMap::from_pose(robot_pose);
  cgal::PosedRobot robot(scene_->robot, map);
  cgal::exact_collide(*scene_, robot, scene_->margin(map.t), request, result);
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start);
  counters_.collision_queries.fetch_add(1, std::memory_order_relaxed);
  counters_.collision_ns.fetch_add(static_cast<std::uint64_t>(ns.count()), std::memory_order_relaxed);
}

void CgalBackend::distance(const Pose& robot_pose, const DistanceRequest& request, DistanceResult& result) const {
  const auto start = std::chrono::steady_clock::now();
  const cgal::RigidMap map = cgal::RigidMap::from_pose(robot_pose);
  cgal::PosedRobot robot(scene_->robot, map);
  cgal::exact_distance(*scene_, *proximity_, robot, scene_->margin(map.t), request, result);
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start);
  counters_.distance_queries.fetch_add(1, std::memory_order_relaxed);
  counters_.distance_ns.fetch_add(static_cast<std::uint64_t>(ns.count()), std::memory_order_relaxed);
}

void CgalBackend::contacts(const Pose& robot_pose, const ContactRequest& request, ContactResult& result) const {
  const auto start = std::chrono::steady_clock::now();
  const cgal::RigidMap map = cgal::RigidMap::from_pose(robot_pose);
  cgal::PosedRobot robot(scene_->robot, map);
  cgal::exact_contacts(*scene_, *proximity_, robot, scene_->margin(map.t), request, result);
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start);
  counters_.contact_queries.fetch_add(1, std::memory_order_relaxed);
  counters_.contact_ns.fetch_add(static_cast<std::uint64_t>(ns.count()), std::memory_order_relaxed);
}

void CgalBackend::clearance(const Pose& robot_pose, const ClearanceRequest& request, ClearanceResult& result) const {
  const auto start = std::chrono::steady_clock::now();
  const cgal::RigidMap map = cgal::RigidMap::from_pose(robot_pose);
  cgal::PosedRobot robot(scene_->robot, map);
  cgal::exact_clearance(*scene_, *proximity_, robot, scene_->margin(map.t), request, result);
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start);
  counters_.clearance_queries.fetch_add(1, std::memory_order_relaxed);
  counters_.clearance_ns.fetch_add(static_cast<std::uint64_t>(ns.count()), std::memory_order_relaxed);
}

std::unique_ptr<CollisionBackend> make_cgal_backend(const Scene& scene) {
  return std::make_unique<CgalBackend>(scene);
}

}  // namespace rrrt::geometry

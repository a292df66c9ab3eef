#include "geometry/cgal/cgal_backend.h"

#include "geometry/cgal/exact_collision.h"
#include "geometry/cgal/exact_proximity.h"
#include "geometry/cgal/exact_scene.h"
#include "geometry/cgal/exact_scene_cache.h"
#include "geometry/cgal/proximity_scene.h"
#include "geometry/cgal/tree_walk.h"

#include <atomic>
#include <chrono>

namespace rrrt::geometry {

namespace {

/// Poses the robot, runs `query(robot, margin)`, and counts it with its time;
/// `tests` gets the query's tree-walk tests.
template <class Query>
void posed_query(const cgal::ExactScene& scene, const Pose& pose, std::atomic<std::uint64_t>& count,
                 std::atomic<std::uint64_t>& ns, std::uint64_t& tests, Query&& query) {
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t tests_before = cgal::walk_tests();
  const cgal::RigidMap map = cgal::RigidMap::from_pose(pose);
  cgal::PosedRobot robot(scene.robot, map);
  query(robot, scene.margin(map.t));
  tests = cgal::walk_tests() - tests_before;
  const auto d = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start);
  count.fetch_add(1, std::memory_order_relaxed);
  ns.fetch_add(static_cast<std::uint64_t>(d.count()), std::memory_order_relaxed);
}

}  // namespace

CgalBackend::CgalBackend(const Scene& scene)
    : scene_(cgal::cached_exact_scene(scene)), proximity_(cgal::ProximityScene::build(*scene_)) {}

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
  posed_query(
      *scene_, robot_pose, counters_.collision_queries, counters_.collision_ns, result.tests,
      [&](cgal::PosedRobot& robot, double margin) { cgal::exact_collide(*scene_, robot, margin, request, result); });
}

void CgalBackend::distance(const Pose& robot_pose, const DistanceRequest& request, DistanceResult& result) const {
  posed_query(*scene_, robot_pose, counters_.distance_queries, counters_.distance_ns, result.tests,
              [&](cgal::PosedRobot& robot, double margin) {
                cgal::exact_distance(*scene_, *proximity_, robot, margin, request, result);
              });
}

void CgalBackend::contacts(const Pose& robot_pose, const ContactRequest& request, ContactResult& result) const {
  posed_query(*scene_, robot_pose, counters_.contact_queries, counters_.contact_ns, result.tests,
              [&](cgal::PosedRobot& robot, double margin) {
                cgal::exact_contacts(*scene_, *proximity_, robot, margin, request, result);
              });
}

void CgalBackend::clearance(const Pose& robot_pose, const ClearanceRequest& request, ClearanceResult& result) const {
  posed_query(*scene_, robot_pose, counters_.clearance_queries, counters_.clearance_ns, result.tests,
              [&](cgal::PosedRobot& robot, double margin) {
                cgal::exact_clearance(*scene_, *proximity_, robot, margin, request, result);
              });
}

std::unique_ptr<CollisionBackend> make_cgal_backend(const Scene& scene) { return std::make_unique<CgalBackend>(scene); }

}  // namespace rrrt::geometry

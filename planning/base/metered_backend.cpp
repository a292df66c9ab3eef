#include "planning/base/metered_backend.h"

#include <chrono>

namespace rrrt::planning {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

bool MeteredBackend::in_collision(const geometry::Pose& pose) {
  geometry::CollisionResult result;
  geometry::CollisionRequest request;
  request.hint = &recent_hits_;
  collide(pose, request, result);
  return result.in_collision || result.status == geometry::QueryStatus::Undecided;
}

void MeteredBackend::collide(const geometry::Pose& pose, const geometry::CollisionRequest& request,
                             geometry::CollisionResult& result) {
  const auto t0 = Clock::now();
  backend_->collide(pose, request, result);
  stats_->collision_time += since(t0);
  ++stats_->collision_count;
  stats_->collision_tests += result.tests;
}

void MeteredBackend::distance(const geometry::Pose& pose, const geometry::DistanceRequest& request,
                              geometry::DistanceResult& result) {
  const auto t0 = Clock::now();
  backend_->distance(pose, request, result);
  stats_->distance_time += since(t0);
  ++stats_->distance_count;
  stats_->proximity_tests += result.tests;
}

void MeteredBackend::contacts(const geometry::Pose& pose, const geometry::ContactRequest& request,
                              geometry::ContactResult& result) {
  const auto t0 = Clock::now();
  backend_->contacts(pose, request, result);
  stats_->contact_time += since(t0);
  ++stats_->contact_count;
  stats_->proximity_tests += result.tests;
}

}  // namespace rrrt::planning

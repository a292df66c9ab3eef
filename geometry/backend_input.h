#pragma once
// What the backends check before a scene or a pose reaches their library
// (all of them check scenes alike; fcl and bullet also poses), and how the
// approximate backends time a query: one copy for all.
#include "geometry/pose.h"
#include "geometry/scene.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

namespace rrrt::geometry {

/// "robot mesh 'name'": a mesh named for error messages.
std::string mesh_label(const TriangleMesh& mesh, const std::string& role);

/// Throws InputError for an empty robot, a vertex index out of range or a
/// non-finite coordinate in the robot or any obstacle.
void check_backend_scene(const Scene& scene);

/// The rotation of the pose's normalized quaternion; throws InputError for a
/// non-finite pose or a zero quaternion.
Eigen::Matrix3d checked_rotation(const Pose& pose);

/// Counts one query and adds its wall time to a backend's counters.
class ScopedQueryTimer {
 public:
  ScopedQueryTimer(std::atomic<std::uint64_t>& count, std::atomic<std::uint64_t>& ns)
      : count_(count), ns_(ns), start_(std::chrono::steady_clock::now()) {}
  ~ScopedQueryTimer();
  ScopedQueryTimer(const ScopedQueryTimer&) = delete;
  ScopedQueryTimer& operator=(const ScopedQueryTimer&) = delete;

 private:
  std::atomic<std::uint64_t>& count_;
  std::atomic<std::uint64_t>& ns_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rrrt::geometry

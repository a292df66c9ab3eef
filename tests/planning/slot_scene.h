#pragma once
// Hand-built scenes of the planning tests: a unit cube robot among boxes,
// with the exact backend, and a wall with a slot barely wider than the cube.
#include "planning/base/metered_backend.h"
#include "planning/base/planning_context.h"
#include "planning/certification/local_planner.h"
#include "planning/retraction/retraction.h"
#include "planning/space/se3_space.h"

#include "geometry/collision_backend.h"
#include "geometry/disp.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <memory>
#include <utility>
#include <vector>

namespace rrrt::test::slot {

using namespace rrrt::planning;
using rrrt::geometry::Bounds3;
using rrrt::geometry::Pose;
using rrrt::geometry::Scene;
using V = Eigen::Vector3d;

inline Pose at(double x, double y, double z) { return Pose(V(x, y, z), Eigen::Quaterniond::Identity()); }

inline Bounds3 bounds(double h) {
  Bounds3 b;
  b.min = V(-h, -h, -h);
  b.max = V(h, h, h);
  return b;
}

/// A unit cube robot (body frame centred) over the given obstacle boxes.
struct Fixture {
  explicit Fixture(const std::vector<std::pair<V, V>>& boxes, double half_extent = 5) {
    Scene scene;
    scene.robot = box_mesh(V(-0.5, -0.5, -0.5), V(0.5, 0.5, 0.5));
    for (const auto& [lo, hi] : boxes) scene.obstacles.push_back(box_mesh(lo, hi));
    backend = rrrt::geometry::make_collision_backend("cgal", scene);
    metric = std::make_shared<const rrrt::geometry::DispMetric>(scene.robot);
    space = std::make_shared<const Se3Space>(bounds(half_extent), metric);
    meter = std::make_unique<MeteredBackend>(*backend, stats);
    LocalPlannerSettings s;
    s.resolution = 0.02;
    s.contact_tolerance = 1e-4;
    local = std::make_unique<LocalPlanner>(*space, *meter, *meter, s, stats);
  }

  RetractionOutcome retract(const Pose& q_r, const Pose& q_n, CandidateStrategy strategy, int iterations) {
    RetractionSettings s;
    s.max_iterations = iterations;
    s.contact_eps = 0.02;
    s.trust_region = 0.3;
    s.margin = 1e-4;
    s.strategy = strategy;
    Rng rng(11);
    return Retraction(s).optimize(q_r, q_n, *local, *meter, *metric, rng, nullptr);
  }

  void expect_valid_sequence(const RetractionOutcome& out, const Pose& q_r) {
    double previous = metric->distance(out.sequence.empty() ? q_r : out.sequence.front().pose, q_r) + 1;
    for (const auto& q : out.sequence) {
      EXPECT_FALSE(backend->in_collision(q.pose));
      EXPECT_EQ(q.disp_to_target, metric->distance(q.pose, q_r));
      EXPECT_LT(q.disp_to_target, previous);  // strictly decreasing
      previous = q.disp_to_target;
    }
  }

  PlannerStatistics stats;
  std::unique_ptr<rrrt::geometry::CollisionBackend> backend;
  std::shared_ptr<const rrrt::geometry::DispMetric> metric;
  std::shared_ptr<const Se3Space> space;
  std::unique_ptr<MeteredBackend> meter;
  std::unique_ptr<LocalPlanner> local;
};

// A wall with a slot barely wider than the cube (clearance 0.15 a side).
inline std::shared_ptr<const PlanningContext> slot_context() {
  const std::vector<std::pair<V, V>> wall = {{V(-0.25, -5, -5), V(0.25, -0.65, 5)},
                                             {V(-0.25, 0.65, -5), V(0.25, 5, 5)},
                                             {V(-0.25, -0.65, 0.65), V(0.25, 0.65, 5)},
                                             {V(-0.25, -0.65, -5), V(0.25, 0.65, -0.65)}};
  Fixture f(wall);
  auto ctx = std::make_shared<PlanningContext>();
  ctx->space = f.space;
  ctx->backend = std::shared_ptr<const rrrt::geometry::CollisionBackend>(std::move(f.backend));
  return ctx;
}

}  // namespace rrrt::test::slot

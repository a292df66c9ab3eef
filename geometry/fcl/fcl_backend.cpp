#include "geometry/fcl/fcl_backend.h"

#include "geometry/backend_input.h"

#include <fcl/config.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <vector>

namespace rrrt::geometry {
namespace {

using Model = fcl::BVHModel<fcl::OBBRSSd>;

void add_mesh(Model& model, const TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    tris.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  model.addSubModel(points, tris);
}

fcl::Transform3d transform_of(const Pose& pose) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = checked_rotation(pose);
  tf.translation() = pose.translation;
  return tf;
}

}  // namespace

struct FclBackend::Impl {
  std::shared_ptr<Model> robot;
  std::shared_ptr<Model> obstacles;  // null when there are no obstacle triangles
  std::vector<int> obstacle_of;      // per combined triangle
  std::vector<int> local_of;         // per combined triangle

  TrianglePair pair_of(std::intptr_t robot_tri, std::intptr_t combined) const {
    TrianglePair p;
    p.robot_triangle = static_cast<int>(robot_tri);
    if (combined >= 0 && static_cast<std::size_t>(combined) < obstacle_of.size()) {
      p.obstacle = obstacle_of[static_cast<std::size_t>(combined)];
      p.obstacle_triangle = local_of[static_cast<std::size_t>(combined)];
    }
    return p;
  }
};

FclBackend::FclBackend(const Scene& scene) {
  check_backend_scene(scene);
  auto impl = std::make_unique<Impl>();
  impl->robot = std::make_shared<Model>();
  impl->robot->beginModel();
  add_mesh(*impl->robot, scene.robot);
  impl->robot->endModel();

  std::size_t total = 0;
  for (const auto& obstacle : scene.obstacles) total += obstacle.triangles.size();
  if (total > 0) {
    impl->obstacles = std::make_shared<Model>();
    impl->obstacles->beginModel();
    for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
      if (scene.obstacles[k].empty()) continue;
      add_mesh(*impl->obstacles, scene.obstacles[k]);
      for (std::size_t f = 0; f < scene.obstacles[k].triangles.size(); ++f) {
        impl->obstacle_of.push_back(static_cast<int>(k));
        impl->local_of.push_back(static_cast<int>(f));
      }
    }
    impl->obstacles->endModel();
  }
  impl_ = std::move(impl);
}

FclBackend::~FclBackend() = default;

Capabilities FclBackend::capabilities() const {
  Capabilities caps;
  caps.exact = false;
  caps.distance = true;
  caps.contacts = false;
  caps.containment = false;  // FCL tests surfaces only
  return caps;
}

void FclBackend::collide(const Pose& robot_pose, const CollisionRequest& request, CollisionResult& result) const {
  ScopedQueryTimer timer(counters_.collision_queries, counters_.collision_ns);
  result.clear();
  result.guarantee = Guarantee::Approximate;
  const fcl::Transform3d tf = transform_of(robot_pose);
  if (!impl_->obstacles) return;
  const std::size_t max_pairs = request.first_hit_only ? 1 : std::max<std::size_t>(1, request.max_pairs);
  fcl::CollisionRequestd req(max_pairs, /*enable_contact=*/false);
  fcl::CollisionResultd res;
  fcl::collide(impl_->robot.get(), tf, impl_->obstacles.get(), fcl::Transform3d::Identity(), req, res);
  if (!res.isCollision()) return;
  result.in_collision = true;
  std::vector<fcl::Contactd> contacts;
  res.getContacts(contacts);
  for (const auto& c : contacts) {
    if (result.pairs.size() >= max_pairs) break;
    result.pairs.push_back(impl_->pair_of(c.b1, c.b2));
  }
}

void FclBackend::distance(const Pose& robot_pose, const DistanceRequest&, DistanceResult& result) const {
  ScopedQueryTimer timer(counters_.distance_queries, counters_.distance_ns);
  result = DistanceResult{};
  result.guarantee = Guarantee::Approximate;
  const fcl::Transform3d tf = transform_of(robot_pose);
  if (!impl_->obstacles) return;  // nothing to be near: +inf
  fcl::DistanceRequestd req(/*enable_nearest_points=*/true);
  fcl::DistanceResultd res;
  fcl::distance(impl_->robot.get(), tf, impl_->obstacles.get(), fcl::Transform3d::Identity(), req, res);
  result.distance = std::max(0.0, res.min_distance);
  result.robot_point = res.nearest_points[0];
  result.obstacle_point = res.nearest_points[1];
  result.pair = impl_->pair_of(res.b1, res.b2);
}

}  // namespace rrrt::geometry

// The module's entry points (geometry/backend_module.h).
extern "C" rrrt::geometry::CollisionBackend* rrrt_fcl_make_backend(const rrrt::geometry::Scene* scene) {
  return new rrrt::geometry::FclBackend(*scene);
}

extern "C" void rrrt_fcl_version(std::string* out) { *out = FCL_VERSION; }

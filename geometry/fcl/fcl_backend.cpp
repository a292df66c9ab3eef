#include "geometry/fcl/fcl_backend.h"

#include "geometry/input_error.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <chrono>
#include <cmath>
#include <vector>

namespace rrrt::geometry {
namespace {

using Model = fcl::BVHModel<fcl::OBBRSSd>;

std::string label(const TriangleMesh& mesh, const std::string& role) {
  return role + (mesh.name.empty() ? std::string() : " '" + mesh.name + "'");
}

void validate(const TriangleMesh& mesh, const std::string& what) {
  const auto nv = static_cast<long long>(mesh.vertices.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int v : mesh.triangles[f])
      if (v < 0 || v >= nv)
        throw InputError(what + ": triangle " + std::to_string(f) + " has vertex index " + std::to_string(v) +
                         ", expected an index in [0, " + std::to_string(nv) + ")");
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw InputError(what + ": vertex " + std::to_string(v) +
                       " has a non-finite coordinate, expected finite numbers");
}

void add_mesh(Model& model, const TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    tris.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  model.addSubModel(points, tris);
}

fcl::Transform3d transform_of(const Pose& pose) {
  const Eigen::Vector4d q = pose.rotation.coeffs();
  if (!q.allFinite() || !pose.translation.allFinite())
    throw InputError("robot pose has a non-finite coordinate (expected finite x y z qx qy qz qw)");
  if (!(q.norm() > 0)) throw InputError("robot pose has a zero quaternion (expected a unit quaternion)");
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::Quaterniond(q / q.norm()).toRotationMatrix();
  tf.translation() = pose.translation;
  return tf;
}

class ScopedTimer {
 public:
  ScopedTimer(std::atomic<std::uint64_t>& count, std::atomic<std::uint64_t>& ns)
      : count_(count), ns_(ns), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    const auto d = std::chrono::steady_clock::now() - start_;
    count_.fetch_add(1, std::memory_order_relaxed);
    ns_.fetch_add(static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(d).count()),
                  std::memory_order_relaxed);
  }

 private:
  std::atomic<std::uint64_t>& count_;
  std::atomic<std::uint64_t>& ns_;
  std::chrono::steady_clock::time_point start_;
};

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
  const std::string robot_label = label(scene.robot, "robot mesh");
  if (scene.robot.empty()) throw InputError(robot_label + " has no triangles, expected a non-empty robot");
  validate(scene.robot, robot_label);
  auto impl = std::make_unique<Impl>();
  impl->robot = std::make_shared<Model>();
  impl->robot->beginModel();
  add_mesh(*impl->robot, scene.robot);
  impl->robot->endModel();

  std::size_t total = 0;
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    validate(scene.obstacles[k], label(scene.obstacles[k], "obstacle " + std::to_string(k) + " mesh"));
    total += scene.obstacles[k].triangles.size();
  }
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
  ScopedTimer timer(counters_.collision_queries, counters_.collision_ns);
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
  ScopedTimer timer(counters_.distance_queries, counters_.distance_ns);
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

std::unique_ptr<CollisionBackend> make_fcl_backend(const Scene& scene) { return std::make_unique<FclBackend>(scene); }

}  // namespace rrrt::geometry

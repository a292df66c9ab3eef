#include "geometry/bullet/bullet_backend.h"

#include "geometry/backend_input.h"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <BulletCollision/Gimpact/btGImpactCollisionAlgorithm.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>
#include <LinearMath/btScalar.h>

#include <algorithm>
#include <mutex>
#include <vector>

namespace rrrt::geometry {
namespace {

/// A mesh as the flat arrays Bullet's btIndexedMesh points into.
struct FlatMesh {
  std::vector<double> coordinates;  // x y z per vertex
  std::vector<int> indices;         // three per triangle
  int obstacle = kNone;             // for obstacle parts: the index into Scene::obstacles

  FlatMesh(const TriangleMesh& mesh, int obstacle_index) : obstacle(obstacle_index) {
    for (const auto& v : mesh.vertices) coordinates.insert(coordinates.end(), {v.x(), v.y(), v.z()});
    for (const auto& t : mesh.triangles) indices.insert(indices.end(), {t[0], t[1], t[2]});
  }
  btIndexedMesh indexed() const {
    btIndexedMesh m;
    m.m_numTriangles = static_cast<int>(indices.size() / 3);
    m.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(indices.data());
    m.m_triangleIndexStride = 3 * sizeof(int);
    m.m_numVertices = static_cast<int>(coordinates.size() / 3);
    m.m_vertexBase = reinterpret_cast<const unsigned char*>(coordinates.data());
    m.m_vertexStride = 3 * sizeof(double);
    m.m_indexType = PHY_INTEGER;
    m.m_vertexType = PHY_DOUBLE;
    return m;
  }
};

/// The robot: a GImpact mesh (one part), all margins zero.
struct RobotMesh {
  btTriangleIndexVertexArray arrays;
  std::unique_ptr<btGImpactMeshShape> shape;

  explicit RobotMesh(const FlatMesh& mesh) {
    arrays.addIndexedMesh(mesh.indexed(), PHY_INTEGER);
    shape = std::make_unique<btGImpactMeshShape>(&arrays);
    shape->setMargin(0);  // the shape's and its part's (their triangles take it on)
    shape->updateBound();
  }
};

/// The obstacles: one static BVH triangle mesh, one part per obstacle, margin zero.
struct WorldMesh {
  btTriangleIndexVertexArray arrays;
  std::unique_ptr<btBvhTriangleMeshShape> shape;

  explicit WorldMesh(const std::vector<FlatMesh>& parts) {
    for (const auto& p : parts) arrays.addIndexedMesh(p.indexed(), PHY_INTEGER);
    shape = std::make_unique<btBvhTriangleMeshShape>(&arrays, /*useQuantizedAabbCompression=*/true);
    shape->setMargin(0);  // GImpact gives each world triangle this margin
  }
};

/// Everything one query touches: Bullet's shapes and dispatcher keep state
/// while a query runs, so each concurrent query has its own.
/// Pools for the few manifolds and algorithms one query holds at a time
/// (Bullet's defaults are sized for a physics world).
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 16;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  return info;
}

struct QueryWorld {
  btDefaultCollisionConfiguration configuration{small_pools()};
  btCollisionDispatcher dispatcher{&configuration};
  btDispatcherInfo info;
  RobotMesh robot;
  WorldMesh world;
  btCollisionObject robot_object, world_object;

  QueryWorld(const FlatMesh& robot_mesh, const std::vector<FlatMesh>& world_parts)
      : robot(robot_mesh), world(world_parts) {
    btGImpactCollisionAlgorithm::registerAlgorithm(&dispatcher);
    robot_object.setCollisionShape(robot.shape.get());
    world_object.setCollisionShape(world.shape.get());
  }
};

/// Receives the contact points of the triangle pairs: the distinct pairs
/// with a contact at distance <= 0 (touching or overlapping), up to a limit.
class PairCollector : public btManifoldResult {
 public:
  PairCollector(const btCollisionObjectWrapper* robot, const btCollisionObjectWrapper* world, std::size_t max_pairs,
                const std::vector<FlatMesh>& world_parts)
      : btManifoldResult(robot, world), max_pairs_(max_pairs), world_parts_(world_parts) {}

  void addContactPoint(const btVector3&, const btVector3&, btScalar depth) override {
    if (!(depth <= 0)) return;  // a closest point GJK reports short of contact
    colliding_ = true;
    TrianglePair pair;
    pair.robot_triangle = m_index0;
    if (m_partId1 >= 0 && static_cast<std::size_t>(m_partId1) < world_parts_.size()) {
      pair.obstacle = world_parts_[static_cast<std::size_t>(m_partId1)].obstacle;
      pair.obstacle_triangle = m_index1;
    }
    const auto same = [&](const TrianglePair& p) {
      return p.robot_triangle == pair.robot_triangle && p.obstacle == pair.obstacle &&
             p.obstacle_triangle == pair.obstacle_triangle;
    };
    if (pairs_.size() < max_pairs_ && std::none_of(pairs_.begin(), pairs_.end(), same)) pairs_.push_back(pair);
  }
  bool colliding() const { return colliding_; }
  const std::vector<TrianglePair>& pairs() const { return pairs_; }

 private:
  std::size_t max_pairs_;
  const std::vector<FlatMesh>& world_parts_;
  bool colliding_ = false;
  std::vector<TrianglePair> pairs_;
};

btTransform transform_of(const Pose& pose) {
  const Eigen::Matrix3d r = checked_rotation(pose);
  const btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return btTransform(basis, btVector3(pose.translation.x(), pose.translation.y(), pose.translation.z()));
}

}  // namespace

struct BulletBackend::Impl {
  std::vector<FlatMesh> robot, world_parts;  // world_parts empty: nothing to collide with

  std::mutex mutex;                               // guards `idle`
  std::vector<std::unique_ptr<QueryWorld>> idle;  // built worlds not in use by a query

  /// A world for one query, returned to the pool when the query ends.
  class Lease {
   public:
    explicit Lease(Impl& impl) : impl_(impl) {
      {
        std::lock_guard<std::mutex> lock(impl.mutex);
        if (!impl.idle.empty()) {
          world_ = std::move(impl.idle.back());
          impl.idle.pop_back();
        }
      }
      if (!world_) world_ = std::make_unique<QueryWorld>(impl.robot.front(), impl.world_parts);
    }
    ~Lease() {
      std::lock_guard<std::mutex> lock(impl_.mutex);
      impl_.idle.push_back(std::move(world_));
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    QueryWorld& operator*() const { return *world_; }

   private:
    Impl& impl_;
    std::unique_ptr<QueryWorld> world_;
  };
};

BulletBackend::BulletBackend(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  check_backend_scene(scene);
  impl_->robot.emplace_back(scene.robot, kNone);
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
    if (!scene.obstacles[k].empty()) impl_->world_parts.emplace_back(scene.obstacles[k], static_cast<int>(k));
  // Build the first world now: bad input to Bullet shows here, not in a query.
  if (!impl_->world_parts.empty()) Impl::Lease first(*impl_);
}

BulletBackend::~BulletBackend() = default;

Capabilities BulletBackend::capabilities() const {
  Capabilities caps;
  caps.exact = false;
  caps.distance = false;  // Bullet's distances are for convex shapes
  caps.contacts = false;
  caps.containment = false;  // surfaces only
  return caps;
}

void BulletBackend::collide(const Pose& robot_pose, const CollisionRequest& request, CollisionResult& result) const {
  ScopedQueryTimer timer(counters_.collision_queries, counters_.collision_ns);
  result.clear();
  result.guarantee = Guarantee::Approximate;
  const btTransform tf = transform_of(robot_pose);
  if (impl_->world_parts.empty()) return;
  Impl::Lease lease(*impl_);
  QueryWorld& w = *lease;
  w.robot_object.setWorldTransform(tf);
  const btCollisionObjectWrapper robot(nullptr, w.robot.shape.get(), &w.robot_object, tf, -1, -1);
  const btCollisionObjectWrapper world(nullptr, w.world.shape.get(), &w.world_object,
                                       w.world_object.getWorldTransform(), -1, -1);
  const std::size_t max_pairs = request.first_hit_only ? 1 : std::max<std::size_t>(1, request.max_pairs);
  PairCollector collector(&robot, &world, max_pairs, impl_->world_parts);
  btCollisionAlgorithm* algorithm = w.dispatcher.findAlgorithm(&robot, &world, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  algorithm->processCollision(&robot, &world, w.info, &collector);
  algorithm->~btCollisionAlgorithm();  // releases its manifold
  w.dispatcher.freeCollisionAlgorithm(algorithm);
  result.in_collision = collector.colliding();
  result.pairs = collector.pairs();
}

}  // namespace rrrt::geometry

// The module's entry points (geometry/backend_module.h).
extern "C" rrrt::geometry::CollisionBackend* rrrt_bullet_make_backend(const rrrt::geometry::Scene* scene) {
  return new rrrt::geometry::BulletBackend(*scene);
}

extern "C" void rrrt_bullet_version(std::string* out) {
  const int v = btGetVersion();  // the library's, e.g. 324 for 3.24
  *out = std::to_string(v / 100) + "." + std::to_string(v % 100) +
         (btIsDoublePrecision() ? " (double precision)" : " (single precision)");
}

#pragma once
// The approximate Bullet backend ("bullet"). Bullet-free header (pimpl).
// Built as the module rrrt_bullet, which make_collision_backend opens
// (backend_module.h).
#include "geometry/collision_backend.h"
#include "geometry/scene.h"

#include <memory>
#include <string>

namespace rrrt::geometry {

/// Collision through Bullet 3 (the double-precision build of Debian's
/// libbullet-dev), for validating Bullet against the exact backend.
///
/// Concave against concave: the robot is a btGImpactMeshShape (Bullet's shape
/// for moving concave meshes), the obstacles one static
/// btBvhTriangleMeshShape with one mesh part per non-empty obstacle (so a
/// witness names its obstacle and triangle), collided by
/// btGImpactCollisionAlgorithm: each world triangle in the robot's box is
/// tested against the robot's box tree, and each overlapping triangle pair
/// by Bullet's convex-convex algorithm (GJK; EPA when they penetrate).
/// GImpact against GImpact would test pairs with GImpact's one-sided
/// clipping method instead, which calls parallel triangles far apart
/// colliding (docs/validation.md). Every margin (shapes and triangles) is
/// zero; a pose collides when Bullet adds a contact point at distance <= 0.
///
/// Floating point throughout: answers are Guarantee::Approximate and may be
/// wrong at or near contact (tiny gaps, zero-area triangles). Surfaces only:
/// containment is not tested (capabilities().containment is false). No
/// distance query: Bullet's distances (GJK) are for convex shapes, and for a
/// soup it reports only the contacts of close triangle pairs, so distance,
/// contacts and clearance throw std::logic_error. The pose's quaternion is
/// normalized first, as in the exact backend.
///
/// Thread safe: Bullet's shapes and dispatcher keep per-query state (locks
/// of the mesh parts, the algorithm pool, the contact manifold), so each
/// concurrent query takes its own copy of them from a pool, built on first
/// use; copies are identical, so every thread gets the same answers.
class BulletBackend final : public CollisionBackend {
 public:
  explicit BulletBackend(const Scene& scene);  ///< throws InputError (see make_collision_backend)
  ~BulletBackend() override;

  std::string name() const override { return "bullet"; }
  Capabilities capabilities() const override;
  void collide(const Pose& robot_pose, const CollisionRequest& request, CollisionResult& result) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rrrt::geometry

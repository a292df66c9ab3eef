#pragma once
// The approximate FCL backend ("fcl"). FCL-free header (pimpl). Built as the
// module rrrt_fcl, which make_collision_backend opens (backend_module.h).
#include "geometry/collision_backend.h"
#include "geometry/scene.h"

#include <memory>
#include <string>

namespace rrrt::geometry {

/// Collision and distance through FCL 0.7 (BVHModel<OBBRSS>), for speed
/// comparison and for validating FCL against the exact backend.
///
/// The robot is one BVH model in its body frame; all obstacles are one BVH
/// model in the world frame (triangle ids mapped back to obstacle and
/// triangle). Everything is floating point: answers are
/// Guarantee::Approximate and may be wrong at or near contact (touching,
/// coplanar, degenerate triangles). FCL tests surfaces only: a robot wholly
/// inside a closed obstacle (or the reverse) is reported free, so
/// capabilities().containment is false and CollisionRequest::containment is
/// ignored. Distance: FCL's minimum distance between the surfaces with
/// nearest points in the world frame (0 when the surfaces intersect); the
/// upper_bound of a DistanceRequest is not used (the exact minimum is always
/// searched). The pose's quaternion is normalized first, as in the exact
/// backend. Thread safe: queries use only const FCL models.
class FclBackend final : public CollisionBackend {
 public:
  explicit FclBackend(const Scene& scene);  ///< throws InputError (see make_collision_backend)
  ~FclBackend() override;

  std::string name() const override { return "fcl"; }
  Capabilities capabilities() const override;
  void collide(const Pose& robot_pose, const CollisionRequest& request, CollisionResult& result) const override;
  void distance(const Pose& robot_pose, const DistanceRequest& request, DistanceResult& result) const override;

 private:
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

}  // namespace rrrt::geometry

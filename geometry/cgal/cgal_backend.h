#pragma once
// The exact collision backend ("cgal"). CGAL-free header (pimpl).
#include "geometry/collision_backend.h"
#include "geometry/scene.h"

#include <memory>
#include <string>

namespace rrrt::geometry {

namespace cgal {
struct ExactScene;
struct ProximityScene;
}  // namespace cgal

/// Exact collision queries on triangle soups.
///
/// Built once over a Scene: an OBB tree over the robot in its body frame and
/// one over all obstacle triangles in the world frame. A query poses the
/// robot (RigidMap: x -> R x + t in double, R from the normalized
/// quaternion), walks both trees together, culling pairs of boxes with a
/// separating-axis test widened by a rounding bound (so no truly
/// intersecting pair is ever culled), and decides every surviving triangle
/// pair with CGAL's exact predicates (Epick) on the posed double
/// coordinates.
///
/// What is exact: for the posed coordinates (robot vertices after one
/// rounding each by the pose; obstacle vertices as given), the answer is
/// the exact answer. Touching (a shared point) counts as collision.
/// Degenerate triangles are classified exactly as segments or points and
/// tested as such; none is dropped.
///
/// Containment: a connected component of a mesh is closed when every edge
/// is shared by exactly two triangles with opposite directions (by
/// coordinates; see geometry/cgal/soup_topology.h). When no surfaces meet,
/// the robot inside the closed components of an obstacle, or an obstacle
/// component inside the closed robot, is a collision (nonzero winding
/// number, exact ray crossings). Open soups bound nothing: a robot inside an
/// open box is free. Winding-number rule: overlapping closed shells in one
/// mesh are filled where any of them is; a cavity is empty only if its
/// shell is oriented opposite to the outer one. A query whose every ray
/// is degenerate reports QueryStatus::Undecided (never free).
///
/// Speed: robot vertices, node boxes and triangle shapes are posed lazily,
/// only where the walk reaches them; triangles with identical corner
/// coordinates (double-sided soups) share one tree leaf, and a hit on it is
/// reported for every member. Compared with FCL's OBBRSS on the OMPL.app
/// problems by tests/bench/collision_bench.cpp and `rrrt validate`.
///
/// Thread safety: queries are const and may run concurrently; per-query
/// scratch is thread-local. Counters are atomics.
class CgalBackend final : public CollisionBackend {
 public:
  explicit CgalBackend(const Scene& scene);  ///< throws InputError (see make_collision_backend)
  ~CgalBackend() override;

  std::string name() const override { return "cgal"; }
  Capabilities capabilities() const override;
  void collide(const Pose& robot_pose, const CollisionRequest& request, CollisionResult& result) const override;
  /// Minimum distance robot-obstacles with witnesses (geometry/cgal/exact_proximity.h):
  /// 0 exactly when collide() reports collision (containment included);
  /// otherwise the closest points of the two soups in double, never 0.
  void distance(const Pose& robot_pose, const DistanceRequest& request, DistanceResult& result) const override;
  /// The paper's contact query: feature pairs within eps, sides by exact
  /// orientation predicates on the same posed coordinates as collide().
  void contacts(const Pose& robot_pose, const ContactRequest& request, ContactResult& result) const override;
  /// The certification query (geometry/cgal/exact_proximity.h): box lower
  /// bounds, the exact intersection predicate and the double closest points
  /// of disjoint triangles less a relative 1e-9; stops at the first pair
  /// closer than required. Much cheaper than distance() where the answer is
  /// clear by a margin, since boxes prune as soon as they are far enough.
  void clearance(const Pose& robot_pose, const ClearanceRequest& request, ClearanceResult& result) const override;

  /// The prepared scene, for other exact queries in geometry/cgal/.
  const cgal::ExactScene& exact_scene() const { return *scene_; }

 private:
  std::shared_ptr<const cgal::ExactScene> scene_;
  std::shared_ptr<const cgal::ProximityScene> proximity_;  ///< trees for distance and contacts
};

/// make_collision_backend("cgal", scene).
std::unique_ptr<CollisionBackend> make_cgal_backend(const Scene& scene);

}  // namespace rrrt::geometry

#pragma once
// The exact collision query on a prepared scene: surfaces, then containment.
//
// Internal to geometry/cgal/ (includes CGAL).
#include "geometry/cgal/exact_scene.h"
#include "geometry/collision_backend.h"

namespace rrrt::geometry::cgal {

/// Whether a point is inside a solid, by an exact winding-number count.
enum class Inside { No, Yes, Undecided };

/// Surface intersection of the posed robot with all obstacles, then (when
/// requested and no surface pair was found) containment against closed
/// components. Fills `result` (cleared first). `margin`: the culling margin
/// for this pose (ExactScene::margin).
///
/// Surfaces: every robot/obstacle triangle pair whose boxes cannot be
/// separated goes to the exact predicate for the two point sets (touching
/// counts). Containment: when no surfaces meet, each connected component of
/// the robot lies in a single cell of the obstacles' surfaces, so one vertex
/// per robot component decides whether it is inside the closed components of
/// an obstacle (and one vertex per obstacle component whether it is inside
/// the closed robot). Open components bound nothing: only their surfaces
/// count.
void exact_collide(const ExactScene& scene, PosedRobot& robot, double margin, const CollisionRequest& request,
                   CollisionResult& result);

/// The containment part of exact_collide alone, for a pose whose surfaces
/// are known not to meet: sets in_collision, by_containment and the
/// obstacle, or status Undecided (result not cleared).
void exact_containment(const ExactScene& scene, PosedRobot& robot, double margin, CollisionResult& result);

/// Whether world point `p` is inside (or on) the closed components of
/// obstacle `k`: winding number of those components about p, counted along
/// a ray with exact predicates; a ray through an edge or vertex is replaced
/// by another. Undecided only if every ray of a fixed set is degenerate.
Inside point_in_obstacle(const ExactScene& scene, std::int32_t k, const Point& p, double margin);

/// Whether world point `p` is inside (or on) the closed components of the
/// posed robot (same method).
Inside point_in_robot(PosedRobot& robot, const Point& p, double margin);

}  // namespace rrrt::geometry::cgal

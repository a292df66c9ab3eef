#pragma once
// The exact backend's distance and contact queries on a prepared scene.
//
// Internal to geometry/cgal/ (includes CGAL). Both walk the proximity trees
// (proximity_scene.h: the soups without repeated triangles) with their own
// traversal traits beside the collision query's (tree_walk.h), and decide
// touching with the collision query's exact predicate on the same posed
// robot, so "touching" means the same thing for every query.
#include "geometry/cgal/exact_scene.h"
#include "geometry/cgal/proximity_scene.h"
#include "geometry/collision_backend.h"

namespace rrrt::geometry::cgal {

/// Minimum distance between the posed robot and every obstacle.
///
/// A depth-first walk of the two proximity trees, nearer child pair first,
/// pruning box pairs whose distance lower bound (obb_distance_lower_bound)
/// is not below the best distance so far (or request.upper_bound). Every
/// intersecting triangle pair reaches a leaf (its bound is 0), where the
/// exact intersection predicate is asked first: touching stops the walk with
/// distance exactly 0 (witnesses: the pair's closest points in double,
/// approximately on the intersection). Otherwise the closest points of the
/// (then proven disjoint) pair are computed in double
/// (closest_points_disjoint_triangles). When no surfaces meet, the exact
/// containment test decides (distance 0, zero witnesses, when contained).
/// The value is then correct to rounding (a few ulps of the coordinates'
/// magnitude) and never 0: a gap that rounds to 0 is reported as the
/// smallest positive double. "Touching" means what it means for the
/// collision query: the same predicate on the same posed robot.
void exact_distance(const ExactScene& scene, const ProximityScene& prox, PosedRobot& robot, double margin,
                    const DistanceRequest& request, DistanceResult& result);

/// The contact query: every feature pair within request.eps (see
/// contact_features.h), closest first, at most request.max_pairs; and the
/// exact collision answer in result.in_collision. Repeated triangles take
/// part once (their first copy: that copy's corner order defines the face
/// orientation exact_side refers to).
void exact_contacts(const ExactScene& scene, const ProximityScene& prox, PosedRobot& robot, double margin,
                    const ContactRequest& request, ContactResult& result);

/// The certification query (ClearanceRequest): a walk of the proximity
/// trees, riskiest pair first, pruning every box pair that one of its
/// separating axes keeps apart under the request's motion
/// (obb_motion_reach, with the robot node's box for the rotation part). A
/// remaining triangle pair is clear when the plane normal to its closest
/// points' direction (computed in double) separates the triangles by more
/// than each robot corner's motion along that normal, the gaps less a
/// relative 1e-9 and the culling margin; since the closest points lie at
/// distance d, this holds whenever d exceeds the motion in all directions.
/// The first pair that falls short stops the walk, and the exact
/// intersection predicate then tells touching (in_collision) from short.
/// Containment is not tested.
void exact_clearance(const ExactScene& scene, const ProximityScene& prox, PosedRobot& robot, double margin,
                     const ClearanceRequest& request, ClearanceResult& result);

}  // namespace rrrt::geometry::cgal

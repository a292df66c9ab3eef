#pragma once
// The degenerate-mesh suite: small scenes where floating-point collision
// libraries go wrong, each with its exact ground truth.
#include "geometry/exact_reference.h"
#include "geometry/pose.h"
#include "geometry/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace rrrt::datasets {

/// One case of the suite: a scene, a robot pose and the exact answer.
struct DegenerateCase {
  std::string name;       ///< stable identifier, e.g. "vertex_on_face_offset_1e6"
  std::string category;   ///< zero-area, needle, duplicate, flipped, t-junction, non-manifold,
                          ///< coplanar, vertex-face, edge-edge, tiny-gap, offset-1e6, rotated,
                          ///< containment, multi-obstacle
  std::string what;       ///< one line: what the case is and why it is hard
  geometry::Scene scene;  ///< robot in its body frame, obstacles in the world frame
  geometry::Pose pose;    ///< robot pose (body to world)
  /// The answer the case was designed to have (touching counts as collision).
  bool designed_collision = false;
  /// Designed squared distance (scene units squared) for free cases, as the
  /// double nearest the value the generator aimed for; unset when the case
  /// only fixes the collision answer.
  std::optional<double> designed_squared_distance;
  /// Ground truth: geometry::exact_reference() on the posed double
  /// coordinates (CGAL Epeck, brute force over all triangle pairs).
  geometry::ExactReference truth;
};

/// Builds every case of the suite and computes its ground truth.
///
/// Deterministic (no randomness). The cases: zero-area triangles (a point,
/// a collinear triple) on and just off a face; needle triangles piercing and
/// passing 1e-9 beside an edge; duplicated and flipped faces; a T-junction;
/// a non-manifold edge (three fins); coplanar overlap, shared edge, vertex on
/// edge and an in-plane gap of 1e-9; a box resting on a plane; vertex on a
/// slanted face; crossed edges touching and 1e-9 / 1e-15 apart; gaps of 1e-12,
/// 1e-20 and 1e-100; the touching cases again with every coordinate offset by
/// 1e6 (where one ulp is 1.2e-10) including a gap of one ulp; poses with exact
/// 180 and 120 degree rotations and a generic rotation near contact; a robot
/// inside a closed box, inside an open box, an obstacle inside a closed
/// robot, a robot inside inward-oriented and mixed-orientation boxes. About 50 cases, all with at most a few dozen
/// triangles.
std::vector<DegenerateCase> degenerate_suite();

/// The names of the cases, in suite order (without computing ground truth).
std::vector<std::string> degenerate_suite_names();

}  // namespace rrrt::datasets

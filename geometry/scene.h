#pragma once
// What a collision backend is built over: one robot and the obstacles.
#include "geometry/mesh.h"

#include <vector>

namespace rrrt::geometry {

/// One rigid robot (in its body frame) and static obstacles (world frame).
/// Backends are built once over a Scene and queried at robot poses; the
/// meshes are never moved or rebuilt.
struct Scene {
  TriangleMesh robot;                   ///< body frame; poses map it to the world
  std::vector<TriangleMesh> obstacles;  ///< world frame, one entry per obstacle object
};

}  // namespace rrrt::geometry

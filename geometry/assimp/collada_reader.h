#pragma once
// COLLADA through assimp, behind a plain interface (no assimp types), so that
// only geometry/assimp/collada_reader.cpp includes assimp.
#include "geometry/mesh.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>

namespace rrrt::geometry::assimp {

/// A flattened COLLADA scene.
struct ColladaSoup {
  TriangleMesh mesh;                  ///< world-frame triangles, every node's transform applied
  std::size_t faces = 0;              ///< faces after assimp's triangulation (all primitive types)
  std::size_t skipped_primitives = 0; ///< line and point faces, not in the soup
  /// OMPL.app's robot origin: mean of all vertices of all meshes (float sum).
  Eigen::Vector3d ompl_vertex_mean = Eigen::Vector3d::Zero();
  std::size_t ompl_vertex_count = 0;
};

/// Imports `path` with assimp exactly as OMPL.app does (see read_mesh in
/// geometry/mesh_io.h for the conventions) and flattens it. Throws
/// InputError naming the file for anything assimp cannot import, a scene
/// with no triangles, an index out of range or a non-finite coordinate.
ColladaSoup read_collada(const std::string& path);

}  // namespace rrrt::geometry::assimp

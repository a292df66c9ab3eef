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
  TriangleMesh mesh;                   ///< world-frame triangles, every node's transform applied
  std::size_t faces = 0;               ///< faces after assimp's triangulation (all primitive types)
  std::size_t skipped_primitives = 0;  ///< line and point faces, not in the soup
  /// OMPL.app's robot origin: mean of all vertices of all meshes (float sum).
  Eigen::Vector3d ompl_vertex_mean = Eigen::Vector3d::Zero();
  std::size_t ompl_vertex_count = 0;
};

/// OMPL.app's robot center of a mesh file: the mean of the vertices assimp
/// gives with OMPL.app's import flags, over every mesh of every node, summed
/// in float in scene-graph order (OMPL.app's sceneCenter, to the bit).
struct OmplAppCenter {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  std::size_t vertices = 0;  ///< how many vertices were averaged
};

/// OMPL.app's robot center of `path`, any format assimp reads (OBJ, OFF,
/// STL, PLY, COLLADA...). OMPL.app imports every format through assimp with
/// GenNormals and JoinIdenticalVertices, which keep one vertex per distinct
/// (position, normal): a vertex where faces of different normals meet is
/// counted once per normal, so this is not the mean of the file's vertex
/// list. Throws InputError naming `path` when assimp cannot import it or
/// the mean is not finite. The caller validates the file first (read_mesh):
/// this import is only for the center.
OmplAppCenter ompl_app_center(const std::string& path);
/// The same for a file's contents in memory; `extension` ("obj", "off")
/// tells assimp the format; `what` names it in errors.
OmplAppCenter ompl_app_center_of_text(const std::string& text, const std::string& extension, const std::string& what);

/// Imports `path` with assimp exactly as OMPL.app does (see read_mesh in
/// geometry/mesh_io.h for the conventions) and flattens it. Throws
/// InputError naming the file for anything assimp cannot import, a scene
/// with no triangles, an index out of range or a non-finite coordinate.
ColladaSoup read_collada(const std::string& path);

}  // namespace rrrt::geometry::assimp

#pragma once
// From a problem file to the Scene a collision backend is built over.
#include "datasets/problem_file.h"
#include "geometry/mesh_io.h"
#include "geometry/scene.h"

#include <Eigen/Core>

namespace rrrt::datasets {

/// What load_scene read and did, besides the Scene itself.
struct SceneLoadInfo {
  geometry::MeshReadInfo robot;  ///< how the robot mesh was read
  geometry::MeshReadInfo world;  ///< how the world mesh was read
  /// The robot's body-frame origin in the robot mesh's own coordinates: every
  /// robot vertex v became v - robot_origin. Zero for robot_origin = mesh.
  Eigen::Vector3d robot_origin = Eigen::Vector3d::Zero();
};

/// Reads the robot and world meshes of `problem` (read_mesh) with OMPL.app's
/// conventions, so that the problem's start/goal poses and OMPL.app's .path
/// files place the robot as OMPL.app does:
/// - robot_origin = mean (the default): the robot mesh is shifted by minus
///   OMPL.app's robot center, one rule for every format
///   (geometry::ompl_app_robot_origin): the mean of every vertex of every
///   mesh assimp gives with OMPL.app's flags (after GenNormals and
///   JoinIdenticalVertices, so a vertex shared by faces of different normals
///   counts once per normal; line and point meshes included), summed in
///   float as OMPL.app does, to the bit. For OBJ/OFF/STL/PLY this is not the
///   mean of the file's vertex list (the generated flange's differ by 0.31).
///   The subtraction itself is done in double (OMPL.app does it in float),
///   so our body-frame robot is the exact shift of the coordinates as read.
///   robot_origin = mesh: the robot keeps its coordinates.
/// - the world mesh stays as read (world frame): Scene::obstacles holds one
///   obstacle, the whole world mesh, as OMPL.app merges its environment into
///   one model.
/// Throws InputError (naming the mesh file) for any mesh read_mesh rejects.
geometry::Scene load_scene(const Problem& problem, SceneLoadInfo* info = nullptr);

}  // namespace rrrt::datasets

#pragma once
// Reading and writing triangle soups: OFF, OBJ, STL, PLY (CGAL's readers) and
// COLLADA .dae (assimp).
#include "geometry/mesh.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>

namespace rrrt::geometry {

/// The mesh file formats rrrt reads, chosen by the file's extension (any case).
enum class MeshFormat {
  Off,      ///< .off, plain ASCII OFF
  Obj,      ///< .obj, Wavefront OBJ (v and f lines; the rest ignored)
  Stl,      ///< .stl, ASCII or binary
  Ply,      ///< .ply, ASCII or binary (little or big endian)
  Collada,  ///< .dae, COLLADA through assimp
};

/// "OFF", "OBJ", "STL", "PLY", "COLLADA".
std::string to_string(MeshFormat format);

/// The format for `path`'s extension; throws InputError naming the file for an
/// unknown extension.
MeshFormat mesh_format_of(const std::string& path);

/// What read_mesh found besides the soup itself.
struct MeshReadInfo {
  MeshFormat format = MeshFormat::Off;
  /// True when the coordinates passed through 32-bit floats: COLLADA (assimp
  /// stores floats), binary STL, PLY with float properties. The soup is then
  /// exact only to float precision: rrrt's exactness is about the coordinates
  /// as read, not about the decimals in a COLLADA file.
  bool float_coordinates = false;
  std::size_t polygons = 0;               ///< faces in the file (after assimp's triangulation for COLLADA)
  std::size_t polygons_triangulated = 0;  ///< faces with more than 3 corners, fan-triangulated
  /// COLLADA only: line and point primitives in the file. They are not part
  /// of the soup but their vertices count in vertex_mean (as in OMPL.app).
  std::size_t skipped_primitives = 0;
  /// The mean of the vertices OMPL.app averages to find a robot's frame
  /// origin (see read_mesh); vertex_mean_count of them.
  Eigen::Vector3d vertex_mean = Eigen::Vector3d::Zero();
  std::size_t vertex_mean_count = 0;
};

/// Reads a triangle soup from `path`, dispatching on its extension.
///
/// Output: vertices (doubles, in the file's frame; for COLLADA the world frame
/// after flattening) and index triples, exactly as the file has them: nothing
/// is merged, repaired, re-oriented or dropped, with these documented
/// exceptions:
/// - Polygons with more than 3 corners (OFF, OBJ, PLY) are fan-triangulated
///   from their first corner: (v0, vi, vi+1). Exact for convex polygons; a
///   non-convex polygon may get triangles outside its outline (a known
///   limitation, counted in MeshReadInfo::polygons_triangulated).
/// - STL has no vertex indices: CGAL's reader gives points with identical
///   coordinates one index (geometry unchanged).
/// - OBJ/OFF/PLY/STL values beyond positions (normals, colours, texture
///   coordinates, OBJ groups and materials) are ignored.
/// - COLLADA (assimp 5.2, the flags OMPL.app uses: GenNormals, Triangulate,
///   JoinIdenticalVertices, SortByPType, OptimizeGraph, plus
///   ValidateDataStructure): the scene graph is flattened, every vertex
///   mapped by the product of its node's transforms up to the root, computed
///   in double from assimp's float matrices. assimp's default COLLADA up-axis
///   handling is kept (a Z_UP file gets the root rotation (x,y,z) ->
///   (x,z,-y), which OMPL.app's .cfg coordinates assume) and its default unit
///   handling too (the OMPL.app files have no <unit>: scale 1). assimp's
///   JoinIdenticalVertices joins only vertices equal in every attribute
///   (position, normal, ...), so positions may still repeat. Only
///   triangles enter the soup; line and point primitives are skipped and
///   counted. Coordinates are exact only to float precision (assimp stores
///   floats, and OptimizeGraph may pre-transform vertices in float). Before
///   assimp runs, the file is checked for control characters and for index
///   lists (<p>, <vcount>, <v>, <h>, <int_array>) holding anything but digits
///   and whitespace: assimp 5.2 loops forever on those.
///
/// MeshReadInfo::vertex_mean: for COLLADA, OMPL.app's robot origin: the mean
/// of every vertex of every mesh in the imported scene (triangle, line and
/// point meshes, after JoinIdenticalVertices), transformed to the world frame
/// and summed in float in scene-graph order exactly as OMPL.app's
/// sceneCenter does, so the value is OMPL.app's to the bit. For the other
/// formats: the mean (in double) of the vertex list as read.
///
/// Throws InputError naming the file and what is wrong for: a missing or
/// unreadable file, an unknown extension, an empty file or one with no
/// triangles, a truncated or malformed file, a face index out of range, a
/// face with fewer than 3 corners, a NaN or infinite coordinate, counts in a
/// header that the file cannot hold. Never crashes on bad input.
TriangleMesh read_mesh(const std::string& path, MeshReadInfo* info = nullptr);

/// OMPL.app's robot origin for the mesh file `path` (read by read_mesh,
/// which filled `info`): the mean of the vertices assimp gives with OMPL.app's
/// import flags, summed in float as OMPL.app does, for every format (see
/// assimp::ompl_app_center). For COLLADA that is MeshReadInfo::vertex_mean;
/// for OBJ/OFF/STL/PLY the file is imported once more, through assimp, for
/// this value only (the soup itself stays CGAL's double reading). It is not
/// the mean of the file's vertex list: assimp keeps one vertex per distinct
/// position and face normal. Throws InputError naming the file.
Eigen::Vector3d ompl_app_robot_origin(const std::string& path, const MeshReadInfo& info);
/// The same for `mesh` as write_mesh would write it in `format` (OBJ or OFF).
Eigen::Vector3d ompl_app_robot_origin(const TriangleMesh& mesh, MeshFormat format);

/// The text write_mesh writes for `mesh` in `format` (OBJ or OFF; InputError
/// naming `path` for another format, an index out of range or a non-finite
/// vertex).
std::string mesh_text(const TriangleMesh& mesh, MeshFormat format, const std::string& path);

/// Writes `mesh` to `path` as OBJ or OFF (by extension), with 17 significant
/// digits so that reading it back gives the same doubles. Atomic: the data go
/// to a temporary file beside `path` that is renamed into place, so readers
/// never see a half-written mesh. Throws InputError for another extension or
/// when the file cannot be written, and for a mesh with an index out of range.
void write_mesh(const TriangleMesh& mesh, const std::string& path);

}  // namespace rrrt::geometry

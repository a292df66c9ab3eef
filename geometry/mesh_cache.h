#pragma once
// Meshes as read and OMPL.app's robot origins through the scene cache
// (geometry/scene_cache.h), keyed by the file's bytes. Internal to
// geometry/mesh_io.cpp.
#include "geometry/mesh.h"
#include "geometry/mesh_io.h"

#include <Eigen/Core>

#include <functional>
#include <string>

namespace rrrt::geometry::detail {

/// read(path) or, when the cache holds this file's bytes as read before,
/// that soup and its read info (the mesh named `path`). Only a file read
/// without error is stored.
TriangleMesh cached_read(const std::string& path, MeshFormat format, MeshReadInfo& info,
                         const std::function<TriangleMesh(MeshReadInfo&)>& read);

/// compute() or the origin the cache holds for this file's bytes.
Eigen::Vector3d cached_origin(const std::string& path, const std::function<Eigen::Vector3d()>& compute);

}  // namespace rrrt::geometry::detail

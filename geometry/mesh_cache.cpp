#include "geometry/mesh_cache.h"

#include "geometry/mesh_file_text.h"
#include "geometry/scene_cache.h"

#include <filesystem>

namespace rrrt::geometry::detail {
namespace {

// The entry for `path`'s current bytes (a key seeded by `seed`: the format).
CacheEntry file_entry(const std::string& kind, const std::string& path, std::uint64_t seed) {
  const std::string bytes = read_all(path);
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  return {kind, ec ? path : absolute.lexically_normal().string(), hash_bytes(bytes.data(), bytes.size(), seed)};
}

void write_mesh_entry(CacheWriter& out, const TriangleMesh& mesh, const MeshReadInfo& info) {
  out.vector(mesh.vertices);
  out.vector(mesh.triangles);
  out.value(static_cast<std::uint32_t>(info.format));
  out.value(info.float_coordinates);
  out.value(static_cast<std::uint64_t>(info.polygons));
  out.value(static_cast<std::uint64_t>(info.polygons_triangulated));
  out.value(static_cast<std::uint64_t>(info.skipped_primitives));
  out.array(info.vertex_mean.data(), 3);
  out.value(static_cast<std::uint64_t>(info.vertex_mean_count));
}

TriangleMesh read_mesh_entry(CacheReader& in, MeshReadInfo& info) {
  TriangleMesh mesh;
  in.vector(mesh.vertices);
  in.vector(mesh.triangles);
  info.format = static_cast<MeshFormat>(in.value<std::uint32_t>());
  info.float_coordinates = in.value<bool>();
  info.polygons = static_cast<std::size_t>(in.value<std::uint64_t>());
  info.polygons_triangulated = static_cast<std::size_t>(in.value<std::uint64_t>());
  info.skipped_primitives = static_cast<std::size_t>(in.value<std::uint64_t>());
  std::vector<double> mean;
  in.vector(mean);
  if (mean.size() != 3) throw CacheFormatError();
  info.vertex_mean = Eigen::Vector3d(mean[0], mean[1], mean[2]);
  info.vertex_mean_count = static_cast<std::size_t>(in.value<std::uint64_t>());
  if (!in.done()) throw CacheFormatError();
  return mesh;
}

}  // namespace

TriangleMesh cached_read(const std::string& path, MeshFormat format, MeshReadInfo& info,
                         const std::function<TriangleMesh(MeshReadInfo&)>& read) {
  if (!scene_cache_settings().enabled) return read(info);
  const CacheEntry entry = file_entry("mesh", path, static_cast<std::uint64_t>(format) + 1);
  if (const auto mapped = open_cache_entry(entry)) {
    try {
      CacheReader in(mapped->begin(), mapped->end());
      TriangleMesh mesh = read_mesh_entry(in, info);
      mesh.name = path;
      return mesh;
    } catch (const CacheFormatError& e) {
      report_unreadable_entry(entry, e.what());
    }
  }
  TriangleMesh mesh = read(info);
  store_cache_entry(entry, [&](CacheWriter& out) { write_mesh_entry(out, mesh, info); });
  return mesh;
}

Eigen::Vector3d cached_origin(const std::string& path, const std::function<Eigen::Vector3d()>& compute) {
  if (!scene_cache_settings().enabled) return compute();
  const CacheEntry entry = file_entry("robot-origin", path, 0);
  if (const auto mapped = open_cache_entry(entry)) {
    try {
      CacheReader in(mapped->begin(), mapped->end());
      Eigen::Vector3d origin;
      in.raw(origin.data(), sizeof(double) * 3);
      if (in.done()) return origin;
      throw CacheFormatError();
    } catch (const CacheFormatError& e) {
      report_unreadable_entry(entry, e.what());
    }
  }
  const Eigen::Vector3d origin = compute();
  store_cache_entry(entry, [&](CacheWriter& out) { out.raw(origin.data(), sizeof(double) * 3); });
  return origin;
}

}  // namespace rrrt::geometry::detail

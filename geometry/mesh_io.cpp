#include "geometry/mesh_io.h"

#if RRRT_WITH_ASSIMP
#include "geometry/assimp/collada_reader.h"
#endif
#include "geometry/atomic_file.h"
#include "geometry/cgal/mesh_readers.h"
#include "geometry/input_error.h"
#include "geometry/mesh_cache.h"
#include "geometry/mesh_file_checks.h"
#include "geometry/mesh_file_text.h"
#include "geometry/off_plain_reader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace rrrt::geometry {
namespace fs = std::filesystem;

std::string to_string(MeshFormat format) {
  switch (format) {
    case MeshFormat::Off: return "OFF";
    case MeshFormat::Obj: return "OBJ";
    case MeshFormat::Stl: return "STL";
    case MeshFormat::Ply: return "PLY";
    case MeshFormat::Collada: return "COLLADA";
  }
  return "?";
}

MeshFormat mesh_format_of(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".stl") return MeshFormat::Stl;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".dae") return MeshFormat::Collada;
  throw InputError("unknown mesh file extension '" + ext + "' (expected .off, .obj, .stl, .ply or .dae)", path);
}

namespace {

// How a face's corner index reads in the file (OBJ counts from 1).
std::string file_index(MeshFormat format, std::size_t index) {
  if (format == MeshFormat::Obj) {
    // CGAL stores OBJ's relative (negative) indices as count + i, which wraps
    // below zero into huge values.
    if (index > static_cast<std::size_t>(std::numeric_limits<int>::max())) return "before the first vertex";
    return std::to_string(index + 1) + " (OBJ counts from 1)";
  }
  // CGAL reads a negative index of a signed PLY property into size_t: show
  // the value the file holds.
  if (index > static_cast<std::size_t>(std::numeric_limits<long long>::max()))
    return std::to_string(static_cast<long long>(index)) + " (negative)";
  return std::to_string(index);
}

void set_vertex_mean(const TriangleMesh& mesh, MeshReadInfo& info) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : mesh.vertices) sum += p;
  info.vertex_mean_count = mesh.vertices.size();
  info.vertex_mean = mesh.vertices.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(mesh.vertices.size()));
}

// Validates CGAL's soup (CGAL's readers are lenient: OBJ accepts an index one
// past the end and faces with fewer than 3 corners) and fan-triangulates it.
TriangleMesh soup_to_mesh(const std::string& path, MeshFormat format, cgal::PolygonSoup& soup, MeshReadInfo& info) {
  const std::size_t nv = soup.points.size();
  if (nv > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw InputError("mesh has " + std::to_string(nv) + " vertices (more than rrrt can index)", path);
  for (std::size_t v = 0; v < nv; ++v)
    if (!soup.points[v].allFinite())
      throw InputError("vertex " + std::to_string(v) + " has a non-finite coordinate", path);
  if (soup.polygons.empty()) throw InputError(to_string(format) + " file has no faces (expected triangles)", path);

  TriangleMesh mesh;
  mesh.name = path;
  mesh.vertices = std::move(soup.points);
  info.polygons = soup.polygons.size();
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& polygon = soup.polygons[f];
    if (polygon.size() < 3)
      throw InputError(
          "face " + std::to_string(f) + " has " + std::to_string(polygon.size()) + " corners (expected at least 3)",
          path);
    for (std::size_t k = 0; k < polygon.size(); ++k)
      if (polygon[k] >= nv)
        throw InputError("face " + std::to_string(f) + " corner " + std::to_string(k) + " refers to vertex " +
                             file_index(format, polygon[k]) + ", but the file has " + std::to_string(nv) + " vertices",
                         path);
    if (polygon.size() > 3) ++info.polygons_triangulated;
    // Fan from the first corner: the documented rule, exact for convex polygons.
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
      mesh.triangles.push_back(
          {static_cast<int>(polygon[0]), static_cast<int>(polygon[k]), static_cast<int>(polygon[k + 1])});
  }
  set_vertex_mean(mesh, info);
  return mesh;
}

TriangleMesh read_with_cgal(const std::string& path, MeshFormat format, MeshReadInfo& info) {
  cgal::SoupFormat soup_format = cgal::SoupFormat::Off;
  switch (format) {
    case MeshFormat::Off: {
      // The common layout in one pass; anything else through the check and CGAL.
      TriangleMesh mesh;
      if (detail::read_plain_off(detail::read_all(path), path, mesh, info)) {
        set_vertex_mean(mesh, info);
        return mesh;
      }
      detail::check_off_file(path);
      soup_format = cgal::SoupFormat::Off;
      break;
    }
    case MeshFormat::Obj:
      detail::check_obj_file(path);
      soup_format = cgal::SoupFormat::Obj;
      break;
    case MeshFormat::Stl:
      info.float_coordinates = detail::check_stl_file(path);
      soup_format = cgal::SoupFormat::Stl;
      break;
    case MeshFormat::Ply:
      info.float_coordinates = detail::check_ply_file(path);
      soup_format = cgal::SoupFormat::Ply;
      break;
    case MeshFormat::Collada: break;  // not a CGAL format
  }
  cgal::PolygonSoup soup;
  const std::string why = cgal::read_polygon_soup(path, soup_format, soup);
  if (!why.empty()) {
    throw InputError("malformed " + to_string(format) + " file: " + why, path);
  }
  return soup_to_mesh(path, format, soup, info);
}

// The file read by its format's reader (read_mesh adds the cache).
TriangleMesh read_uncached(const std::string& path, MeshFormat format, MeshReadInfo& info);

}  // namespace

#if !RRRT_WITH_ASSIMP
// OMPL.app's robot origin is the mean of the vertices as assimp imports them
// (which merges and splits vertices by its own rules): without assimp it
// cannot be reproduced, and an approximation would move the robot silently.
constexpr const char* kNoAssimpOrigin =
    "robot_origin = mean (OMPL.app's vertex mean) needs assimp, which this build leaves out "
    "(RRRT_WITH_ASSIMP=OFF): set robot_origin = mesh in the problem's [rrrt] section";
#endif

TriangleMesh read_mesh(const std::string& path, MeshReadInfo* info_out) {
  const MeshFormat format = mesh_format_of(path);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError("mesh file does not exist", path);
  if (!fs::is_regular_file(path, ec)) throw InputError("mesh path is not a regular file", path);
  if (fs::file_size(path, ec) == 0) throw InputError("empty mesh file (0 bytes)", path);
  if (!std::ifstream(path)) throw InputError("cannot open mesh file (permissions?)", path);

  MeshReadInfo info;
  info.format = format;
  TriangleMesh mesh = detail::cached_read(
      path, format, info, [&](MeshReadInfo& read_info) { return read_uncached(path, format, read_info); });
  if (info_out) *info_out = info;
  return mesh;
}

namespace {

TriangleMesh read_uncached(const std::string& path, MeshFormat format, MeshReadInfo& info) {
  TriangleMesh mesh;
  if (format == MeshFormat::Collada) {
#if !RRRT_WITH_ASSIMP
    throw InputError("COLLADA (.dae) files need assimp, which this build leaves out (RRRT_WITH_ASSIMP=OFF)", path);
#else
    assimp::ColladaSoup soup = assimp::read_collada(path);
    info.float_coordinates = true;
    info.polygons = soup.faces - soup.skipped_primitives;
    info.skipped_primitives = soup.skipped_primitives;
    info.vertex_mean = soup.ompl_vertex_mean;
    info.vertex_mean_count = soup.ompl_vertex_count;
    mesh = std::move(soup.mesh);
#endif
  } else {
    mesh = read_with_cgal(path, format, info);
  }
  if (mesh.triangles.empty()) throw InputError(to_string(format) + " file has no triangles", path);
  return mesh;
}

}  // namespace

Eigen::Vector3d ompl_app_robot_origin(const std::string& path, const MeshReadInfo& info) {
  if (info.format == MeshFormat::Collada) return info.vertex_mean;  // read_collada computed it
#if RRRT_WITH_ASSIMP
  return detail::cached_origin(path, [&] { return assimp::ompl_app_center(path).center; });
#else
  throw InputError(kNoAssimpOrigin, path);
#endif
}

Eigen::Vector3d ompl_app_robot_origin(const TriangleMesh& mesh, MeshFormat format) {
#if RRRT_WITH_ASSIMP
  const std::string extension = format == MeshFormat::Off ? "off" : "obj";
  return assimp::ompl_app_center_of_text(mesh_text(mesh, format, mesh.name), extension, mesh.name).center;
#else
  (void)format;
  throw InputError(kNoAssimpOrigin, mesh.name);
#endif
}

std::string mesh_text(const TriangleMesh& mesh, MeshFormat format, const std::string& path) {
  if (format != MeshFormat::Obj && format != MeshFormat::Off)
    throw InputError("write_mesh writes .obj and .off only (got " + to_string(format) + ")", path);
  const std::size_t nv = mesh.vertices.size();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k : mesh.triangles[f])
      if (k < 0 || static_cast<std::size_t>(k) >= nv)
        throw InputError("cannot write mesh: triangle " + std::to_string(f) + " refers to vertex " + std::to_string(k) +
                             " of " + std::to_string(nv),
                         path);
  for (std::size_t v = 0; v < nv; ++v)
    if (!mesh.vertices[v].allFinite())
      throw InputError("cannot write mesh: vertex " + std::to_string(v) + " is not finite", path);

  std::ostringstream out;
  out.precision(17);  // max_digits10: reading back gives the same doubles
  if (format == MeshFormat::Off) {
    out << "OFF\n" << nv << " " << mesh.triangles.size() << " 0\n";
    for (const auto& p : mesh.vertices) out << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (const auto& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  } else {
    out << "# rrrt mesh: " << nv << " vertices, " << mesh.triangles.size() << " triangles\n";
    for (const auto& p : mesh.vertices) out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  return out.str();
}

void write_mesh(const TriangleMesh& mesh, const std::string& path) {
  write_file_atomically(path, mesh_text(mesh, mesh_format_of(path), path), "mesh file");
}

}  // namespace rrrt::geometry

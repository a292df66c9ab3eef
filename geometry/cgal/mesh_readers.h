#pragma once
// CGAL's polygon-soup readers behind a plain interface (no CGAL types), so
// that only geometry/cgal/mesh_readers.cpp instantiates them.
#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace rrrt::geometry::cgal {

/// Points and polygons as CGAL's readers return them, unvalidated.
struct PolygonSoup {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<std::size_t>> polygons;
};

enum class SoupFormat { Off, Obj, Stl, Ply };

/// Reads `path` with CGAL::IO::read_OFF / read_OBJ / read_STL / read_PLY
/// (CGAL 5.5) into `soup`. Returns an empty string on success, otherwise why
/// CGAL's reader gave up (it reports only success or failure; exceptions such
/// as std::bad_alloc are caught and reported here). The soup is not
/// validated: indices may be out of range, polygons may have fewer than 3
/// corners, coordinates may be non-finite. Callers must check (mesh_io.cpp
/// does, and it checks what CGAL's readers would mishandle before calling).
std::string read_polygon_soup(const std::string& path, SoupFormat format, PolygonSoup& soup);

}  // namespace rrrt::geometry::cgal

// The only translation unit that instantiates CGAL's mesh readers.
#include "geometry/cgal/mesh_readers.h"

#include "geometry/cgal/cgal_types.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>

#include <exception>
#include <fstream>
#include <new>

namespace rrrt::geometry::cgal {

namespace {

bool read_with_cgal(const std::string& path, SoupFormat format, std::vector<Point>& points,
                    std::vector<std::vector<std::size_t>>& polygons) {
  const auto quiet = CGAL::parameters::verbose(false);
  switch (format) {
    case SoupFormat::Off: {
      std::ifstream in(path);
      CGAL::IO::set_ascii_mode(in);
      return CGAL::IO::read_OFF(in, points, polygons, quiet);
    }
    case SoupFormat::Obj: {
      std::ifstream in(path);
      return CGAL::IO::read_OBJ(in, points, polygons, quiet);
    }
    case SoupFormat::Stl: {
      // CGAL's file-name overload tries binary (then ASCII) on a stream
      // opened in binary mode, which is what both variants need.
      std::vector<std::array<std::size_t, 3>> triangles;
      const bool ok = CGAL::IO::read_STL(path, points, triangles, quiet);
      polygons.reserve(triangles.size());
      for (const auto& t : triangles) polygons.push_back({t[0], t[1], t[2]});
      return ok;
    }
    case SoupFormat::Ply: {
      std::ifstream in(path, std::ios::binary);
      CGAL::IO::set_mode(in, CGAL::IO::BINARY);
      return CGAL::IO::read_PLY(in, points, polygons, quiet);
    }
  }
  return false;
}

}  // namespace

std::string read_polygon_soup(const std::string& path, SoupFormat format, PolygonSoup& soup) {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = read_with_cgal(path, format, points, polygons);
  } catch (const std::bad_alloc&) {
    return "out of memory while reading (a count in the file is too large)";
  } catch (const std::length_error&) {
    return "a count in the file is too large";
  } catch (const std::exception& e) {
    return std::string("CGAL's reader failed: ") + e.what();
  }
  if (!ok) return "CGAL's reader rejected the file";
  soup.points.clear();
  soup.points.reserve(points.size());
  for (const auto& p : points) soup.points.emplace_back(p.x(), p.y(), p.z());
  soup.polygons = std::move(polygons);
  return {};
}

}  // namespace rrrt::geometry::cgal

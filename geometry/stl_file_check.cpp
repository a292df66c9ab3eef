// check_stl_file (mesh_file_checks.h): binary STL when the size matches
// its triangle count, else ASCII STL's token structure.
#include "geometry/mesh_file_checks.h"

#include "geometry/input_error.h"
#include "geometry/mesh_file_text.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace rrrt::geometry::detail {

namespace {

// The token structure CGAL's ASCII STL parser expects: facets of exactly
// three "vertex x y z", closed by "endfacet", the solid closed by "endsolid".
void check_ascii_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int number = 0;
  int facet_line = 0;
  int vertices = 0;
  bool in_facet = false;
  bool ended = false;
  while (std::getline(in, line)) {
    ++number;
    const auto t = split(line);
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] == "facet") {
        if (in_facet) throw InputError("'facet' before the previous facet's 'endfacet'", path, number);
        in_facet = true;
        facet_line = number;
        vertices = 0;
      } else if (t[k] == "vertex") {
        if (!in_facet) throw InputError("'vertex' outside a facet", path, number);
        ++vertices;
        for (std::size_t j = 1; j <= 3; ++j) {
          double v = 0;
          if (k + j >= t.size() || !parse_finite(t[k + j], v))
            throw InputError("vertex coordinate " + (k + j < t.size() ? quoted(t[k + j]) : std::string("(missing)")) +
                                 " is not a finite number",
                             path, number);
        }
        k += 3;
      } else if (t[k] == "endfacet") {
        if (!in_facet) throw InputError("'endfacet' without 'facet'", path, number);
        if (vertices != 3)
          throw InputError("facet has " + std::to_string(vertices) + " vertices (expected 3: STL holds triangles only)",
                           path, facet_line);
        in_facet = false;
      } else if (t[k] == "endsolid") {
        ended = true;
      }
    }
  }
  if (in_facet) throw InputError("ASCII STL ends inside a facet (truncated file?)", path, facet_line);
  if (!ended) throw InputError("ASCII STL has no 'endsolid' (truncated file?)", path);
}

}  // namespace

bool check_stl_file(const std::string& path) {
  const std::string data = read_all(path);
  if (data.empty()) throw InputError("empty STL file", path);
  std::size_t ws = 0;
  while (ws < data.size() && std::isspace(static_cast<unsigned char>(data[ws]))) ++ws;
  // CGAL's test: the first word is "solid" followed by a newline or a space.
  const bool starts_solid = data.compare(ws, 5, "solid") == 0 && ws + 5 < data.size() &&
                            (data[ws + 5] == '\n' || data[ws + 5] == '\r' || data[ws + 5] == ' ');
  std::uint32_t n = 0;
  bool binary_consistent = false;
  if (data.size() >= 84) {
    for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(data[80 + static_cast<std::size_t>(k)]);
    binary_consistent = 84 + 50 * static_cast<std::uint64_t>(n) == data.size();
  }
  if (binary_consistent) {
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::size_t facet = 84 + 50 * static_cast<std::size_t>(i);
      for (int k = 0; k < 9; ++k) {
        float value = 0;
        std::memcpy(&value, data.data() + facet + 12 + 4 * static_cast<std::size_t>(k), sizeof value);
        if (!std::isfinite(value))
          throw InputError("binary STL triangle " + std::to_string(i) + " has a non-finite vertex coordinate", path);
      }
    }
    return true;
  }
  if (starts_solid) {
    check_ascii_stl(path);
    return false;
  }
  if (data.size() < 84)
    throw InputError("not an STL file: it does not start with 'solid' and is too short (" +
                         std::to_string(data.size()) + " bytes) for binary STL's 84-byte header",
                     path);
  throw InputError("binary STL header says " + std::to_string(n) + " triangles, which take " +
                       std::to_string(84 + 50 * static_cast<std::uint64_t>(n)) + " bytes, but the file has " +
                       std::to_string(data.size()) + " bytes (truncated or corrupt file)",
                   path);
}

}  // namespace rrrt::geometry::detail

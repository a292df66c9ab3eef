#include "geometry/off_plain_reader.h"
#include "geometry/huge_pages.h"

#include <fast_float/fast_float.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace rrrt::geometry::detail {
namespace {

// A cursor over the file's bytes that reads tokens within one line.
class LineCursor {
 public:
  LineCursor(const char* begin, const char* end) : p_(begin), end_(end) {}

  // Skips spaces and tabs (and a '\r' before the line's end).
  void skip_blanks() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r')) ++p_;
  }
  // The next token on this line, or an empty one at the line's end.
  std::pair<const char*, const char*> token() {
    skip_blanks();
    const char* start = p_;
    while (p_ < end_ && *p_ != ' ' && *p_ != '\t' && *p_ != '\r' && *p_ != '\n') ++p_;
    return {start, p_};
  }
  // True when only blanks remain on this line; moves to the next line.
  bool end_line() {
    skip_blanks();
    if (p_ == end_) return true;
    if (*p_ != '\n') return false;
    ++p_;
    return true;
  }
  // True when nothing but whitespace remains in the file.
  bool at_end_of_file() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n')) ++p_;
    return p_ == end_;
  }
  bool line_is_blank() const { return p_ < end_ && (*p_ == '\n' || *p_ == '\r'); }

 private:
  const char* p_;
  const char* end_;
};

// A whole token of decimal digits (no sign), up to max.
bool read_count(LineCursor& in, long long max, long long& value) {
  const auto [b, e] = in.token();
  if (b == e || *b == '+' || *b == '-') return false;
  const auto r = std::from_chars(b, e, value);
  return r.ec == std::errc() && r.ptr == e && value <= max;
}

// A coordinate as the structural check accepts it and as CGAL's stream reads
// it: digits, sign, point and exponent only, the whole token, finite, and
// neither subnormal nor an underflow to zero (where stream readers differ).
bool read_coordinate(LineCursor& in, double& value) {
  const auto [b, e] = in.token();
  if (b == e) return false;
  bool nonzero_digit = false;
  for (const char* c = b; c < e; ++c) {
    if (!std::strchr("0123456789+-.eE", *c)) return false;
    if (*c >= '1' && *c <= '9') nonzero_digit = true;
    if (*c == 'e' || *c == 'E') break;  // exponent digits do not make the value nonzero
  }
  if (*b == '+') return false;  // streams accept a plus sign, fast_float does not: leave it to them
  const auto r = fast_float::from_chars(b, e, value);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(value)) return false;
  if (value == 0 && nonzero_digit) return false;
  return std::fpclassify(value) != FP_SUBNORMAL;
}

}  // namespace

bool read_plain_off(const std::string& bytes, const std::string& path, TriangleMesh& mesh, MeshReadInfo& info) {
  if (bytes.find('#') != std::string::npos) return false;
  LineCursor in(bytes.data(), bytes.data() + bytes.size());
  const auto magic = in.token();
  if (std::string(magic.first, magic.second) != "OFF" || !in.end_line()) return false;
  const long long int_max = std::numeric_limits<int>::max();
  long long nv = 0, nf = 0, ne = 0;
  if (!read_count(in, int_max, nv) || !read_count(in, int_max, nf) || !read_count(in, int_max / 2, ne) ||
      !in.end_line() || nf == 0)
    return false;
  // Counts the bytes cannot hold (a truncated or hostile header) are the
  // check's to report, before anything is allocated for them.
  const long long shortest_vertex = 6, shortest_face = 8;  // "0 0 0\n", "3 0 0 0\n"
  if (nv > static_cast<long long>(bytes.size()) / shortest_vertex ||
      nf > static_cast<long long>(bytes.size()) / shortest_face)
    return false;
  mesh = TriangleMesh();
  mesh.name = path;
  reserve_huge(mesh.vertices, static_cast<std::size_t>(nv));
  mesh.vertices.resize(static_cast<std::size_t>(nv));
  for (auto& v : mesh.vertices) {
    if (in.line_is_blank()) return false;
    for (int k = 0; k < 3; ++k)
      if (!read_coordinate(in, v[k])) return false;
    if (!in.end_line()) return false;
  }
  reserve_huge(mesh.triangles, static_cast<std::size_t>(nf));
  info.polygons = static_cast<std::size_t>(nf);
  info.polygons_triangulated = 0;
  for (long long f = 0; f < nf; ++f) {
    long long k = 0, first = 0, previous = 0;
    if (in.line_is_blank() || !read_count(in, int_max, k) || k < 3) return false;
    for (long long j = 0; j < k; ++j) {
      long long index = 0;
      if (!read_count(in, nv - 1, index)) return false;
      // Fan from the first corner, as mesh_io does for CGAL's soup.
      if (j == 0) first = index;
      if (j >= 2)
        mesh.triangles.push_back({static_cast<int>(first), static_cast<int>(previous), static_cast<int>(index)});
      previous = index;
    }
    if (!in.end_line()) return false;
    if (k > 3) ++info.polygons_triangulated;
  }
  return in.at_end_of_file();
}

}  // namespace rrrt::geometry::detail

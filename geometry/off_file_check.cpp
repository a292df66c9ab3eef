// check_off_file (mesh_file_checks.h): plain ASCII OFF, header, counts,
// vertex lines and face lines in turn.
#include "geometry/mesh_file_checks.h"

#include "geometry/input_error.h"
#include "geometry/mesh_file_text.h"

#include <fstream>
#include <limits>
#include <utility>
#include <vector>

namespace rrrt::geometry::detail {

namespace {

// Lines with '#' comments removed, blank lines skipped, numbered from 1.
class CommentedLines {
 public:
  explicit CommentedLines(const std::string& path) : in_(path, std::ios::binary) {
    if (!in_) throw InputError("cannot open mesh file", path);
  }
  bool next(std::vector<std::string>& tokens) {
    std::string line;
    while (std::getline(in_, line)) {
      ++number_;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      tokens = split(line);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  int line() const { return number_; }

 private:
  std::ifstream in_;
  int number_ = 0;
};

struct OffCounts {
  long long vertices = -1, faces = -1;
};

// The first line must start with "OFF" (not a variant of it); returns the
// tokens after it (the counts, when they share its line).
std::vector<std::string> read_off_magic(CommentedLines& lines, const std::string& path) {
  std::vector<std::string> t;
  if (!lines.next(t)) throw InputError("empty OFF file (expected the header 'OFF')", path);
  if (t[0] != "OFF") {
    if (t[0].size() > 3 && t[0].compare(t[0].size() - 3, 3, "OFF") == 0)
      throw InputError("unsupported OFF variant " + quoted(t[0]) +
                           " (rrrt reads plain ASCII OFF: 'OFF', then 'vertices faces edges')",
                       path, lines.line());
    throw InputError("not an OFF file: it starts with " + quoted(t[0]) + " (expected 'OFF')", path, lines.line());
  }
  return std::vector<std::string>(t.begin() + 1, t.end());
}

// CGAL's OFF reader skips only whole-line comments; a '#' after data on a
// line is read as data there, so this check and CGAL would see different
// counts (found by the off fuzzer: "OFF#303 0 2000000000 ...").
void reject_comments_after_data(const std::string& path) {
  std::ifstream raw(path, std::ios::binary);
  std::string line;
  for (int number = 1; std::getline(raw, line); ++number) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos && line.find_first_not_of(" \t\r") < hash)
      throw InputError("'#' after data (OFF comments must be whole lines)", path, number);
  }
}

// "vertices faces edges", on the header line or the next one, in the
// ranges CGAL's reader handles.
OffCounts read_off_counts(CommentedLines& lines, std::vector<std::string> counts, const std::string& path) {
  if (counts.empty() && !lines.next(counts))
    throw InputError("OFF file ends after its header (expected 'vertices faces edges')", path);
  if (counts[0] == "BINARY")
    throw InputError("unsupported OFF variant 'OFF BINARY' (rrrt reads plain ASCII OFF)", path, lines.line());
  long long nv = -1, nf = -1, ne = -1;
  if (counts.size() != 3 || !parse_integer(counts[0], nv) || !parse_integer(counts[1], nf) ||
      !parse_integer(counts[2], ne) || nv < 0 || nf < 0 || ne < 0)
    throw InputError("malformed OFF counts line (expected three whole numbers 'vertices faces edges')", path,
                     lines.line());
  const long long int_max = std::numeric_limits<int>::max();
  // CGAL reads the edge count as an int and doubles it (signed overflow for
  // counts above INT_MAX / 2; found by the off fuzzer).
  if (ne > int_max / 2)
    throw InputError(
        "OFF header declares " + std::to_string(ne) + " edges (expected at most " + std::to_string(int_max / 2) + ")",
        path, lines.line());
  if (nv > int_max || nf > int_max)
    throw InputError("OFF header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                         " faces (more than rrrt can index)",
                     path, lines.line());
  OffCounts c;
  c.vertices = nv;
  c.faces = nf;
  return c;
}

// The line of record `index` of `count` (`kind`: "vertices" or "faces").
void next_record(CommentedLines& lines, std::vector<std::string>& t, long long index, long long count, const char* kind,
                 const std::string& path) {
  if (!lines.next(t))
    throw InputError("OFF file ends after " + std::to_string(index) + " of " + std::to_string(count) + " " + kind +
                         " (truncated file?)",
                     path);
}

// nv vertex lines, each starting with three finite numbers.
void check_off_vertices(CommentedLines& lines, long long nv, const std::string& path) {
  std::vector<std::string> t;
  for (long long v = 0; v < nv; ++v) {
    next_record(lines, t, v, nv, "vertices", path);
    double x = 0;
    if (t.size() < 3)
      throw InputError("vertex " + std::to_string(v) + " has " + std::to_string(t.size()) + " values (expected x y z)",
                       path, lines.line());
    for (int k = 0; k < 3; ++k)
      if (!parse_finite(t[static_cast<std::size_t>(k)], x))
        throw InputError("vertex " + std::to_string(v) + ": " + quoted(t[static_cast<std::size_t>(k)]) +
                             " is not a finite number (expected x y z)",
                         path, lines.line());
  }
}

// Face f's line "k i1 .. ik": k >= 3 and k indices in [0, nv).
void check_off_face(const std::vector<std::string>& t, long long f, long long nv, const std::string& path, int line) {
  long long k = 0;
  if (!parse_integer(t[0], k) || k < 0)
    throw InputError("face " + std::to_string(f) + ": corner count " + quoted(t[0]) +
                         " is not a whole number (expected 'k i1 ... ik')",
                     path, line);
  if (k < 3)
    throw InputError("face " + std::to_string(f) + " has " + std::to_string(k) + " corners (expected at least 3)", path,
                     line);
  if (static_cast<long long>(t.size()) - 1 < k)
    throw InputError("face " + std::to_string(f) + " declares " + std::to_string(k) + " corners but lists " +
                         std::to_string(t.size() - 1) + " indices",
                     path, line);
  for (long long j = 1; j <= k; ++j) {
    long long index = 0;
    const std::string& token = t[static_cast<std::size_t>(j)];
    if (!parse_integer(token, index))
      throw InputError("face " + std::to_string(f) + ": vertex index " + quoted(token) + " is not a whole number", path,
                       line);
    if (index < 0 || index >= nv)
      throw InputError("face " + std::to_string(f) + ": vertex index " + std::to_string(index) +
                           " is out of range (the file has " + std::to_string(nv) + " vertices, numbered from 0)",
                       path, line);
  }
}

void check_off_faces(CommentedLines& lines, long long nf, long long nv, const std::string& path) {
  std::vector<std::string> t;
  for (long long f = 0; f < nf; ++f) {
    next_record(lines, t, f, nf, "faces", path);
    check_off_face(t, f, nv, path, lines.line());
  }
}

}  // namespace

void check_off_file(const std::string& path) {
  CommentedLines lines(path);
  std::vector<std::string> after_magic = read_off_magic(lines, path);
  reject_comments_after_data(path);
  const OffCounts counts = read_off_counts(lines, std::move(after_magic), path);
  check_off_vertices(lines, counts.vertices, path);
  check_off_faces(lines, counts.faces, counts.vertices, path);
}

}  // namespace rrrt::geometry::detail

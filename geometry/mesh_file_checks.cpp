#include "geometry/mesh_file_checks.h"

#include "geometry/input_error.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <vector>

namespace rrrt::geometry::detail {

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open mesh file", path);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError("read error", path);
  return data;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string token;
  while (in >> token) out.push_back(token);
  return out;
}

// A decimal number as C++ streams read it (no hex, no inf/nan words), finite
// after conversion: what CGAL's readers accept, minus overflow.
bool parse_finite(const std::string& token, double& value) {
  if (token.empty() || token.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && std::isfinite(value);
}

bool parse_integer(const std::string& token, long long& value) {
  if (token.empty() || token.find_first_not_of("0123456789+-") != std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(token.c_str(), &end, 10);
  return end == token.c_str() + token.size() && errno != ERANGE;
}

std::string quoted(const std::string& s) {
  const std::size_t limit = 40;
  return "'" + (s.size() > limit ? s.substr(0, limit) + "..." : s) + "'";
}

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

}  // namespace

// ---------------------------------------------------------------- OFF

void check_off_file(const std::string& path) {
  CommentedLines lines(path);
  std::vector<std::string> t;
  if (!lines.next(t)) throw InputError("empty OFF file (expected the header 'OFF')", path);
  if (t[0] != "OFF") {
    if (t[0].size() > 3 && t[0].compare(t[0].size() - 3, 3, "OFF") == 0)
      throw InputError("unsupported OFF variant " + quoted(t[0]) +
                           " (rrrt reads plain ASCII OFF: 'OFF', then 'vertices faces edges')",
                       path, lines.line());
    throw InputError("not an OFF file: it starts with " + quoted(t[0]) + " (expected 'OFF')", path, lines.line());
  }
  {
    // CGAL's OFF reader skips only whole-line comments; a '#' after data on
    // a line is read as data there, so this check and CGAL would see
    // different counts (found by the off fuzzer: "OFF#303 0 2000000000 ...").
    std::ifstream raw(path, std::ios::binary);
    std::string line;
    for (int number = 1; std::getline(raw, line); ++number) {
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos && line.find_first_not_of(" \t\r") < hash)
        throw InputError("'#' after data (OFF comments must be whole lines)", path, number);
    }
  }
  std::vector<std::string> counts(t.begin() + 1, t.end());
  if (counts.empty() && !lines.next(counts)) throw InputError("OFF file ends after its header (expected 'vertices faces edges')", path);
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
    throw InputError("OFF header declares " + std::to_string(ne) + " edges (expected at most " +
                         std::to_string(int_max / 2) + ")",
                     path, lines.line());
  if (nv > int_max || nf > int_max)
    throw InputError("OFF header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                         " faces (more than rrrt can index)",
                     path, lines.line());
  for (long long v = 0; v < nv; ++v) {
    if (!lines.next(t))
      throw InputError("OFF file ends after " + std::to_string(v) + " of " + std::to_string(nv) +
                           " vertices (truncated file?)",
                       path);
    double x = 0;
    if (t.size() < 3)
      throw InputError("vertex " + std::to_string(v) + " has " + std::to_string(t.size()) +
                           " values (expected x y z)",
                       path, lines.line());
    for (int k = 0; k < 3; ++k)
      if (!parse_finite(t[static_cast<std::size_t>(k)], x))
        throw InputError("vertex " + std::to_string(v) + ": " + quoted(t[static_cast<std::size_t>(k)]) +
                             " is not a finite number (expected x y z)",
                         path, lines.line());
  }
  for (long long f = 0; f < nf; ++f) {
    if (!lines.next(t))
      throw InputError("OFF file ends after " + std::to_string(f) + " of " + std::to_string(nf) +
                           " faces (truncated file?)",
                       path);
    long long k = 0;
    if (!parse_integer(t[0], k) || k < 0)
      throw InputError("face " + std::to_string(f) + ": corner count " + quoted(t[0]) +
                           " is not a whole number (expected 'k i1 ... ik')",
                       path, lines.line());
    if (k < 3)
      throw InputError("face " + std::to_string(f) + " has " + std::to_string(k) + " corners (expected at least 3)",
                       path, lines.line());
    if (static_cast<long long>(t.size()) - 1 < k)
      throw InputError("face " + std::to_string(f) + " declares " + std::to_string(k) + " corners but lists " +
                           std::to_string(t.size() - 1) + " indices",
                       path, lines.line());
    for (long long j = 1; j <= k; ++j) {
      long long index = 0;
      const std::string& token = t[static_cast<std::size_t>(j)];
      if (!parse_integer(token, index))
        throw InputError("face " + std::to_string(f) + ": vertex index " + quoted(token) + " is not a whole number",
                         path, lines.line());
      if (index < 0 || index >= nv)
        throw InputError("face " + std::to_string(f) + ": vertex index " + std::to_string(index) +
                             " is out of range (the file has " + std::to_string(nv) + " vertices, numbered from 0)",
                         path, lines.line());
    }
  }
}

// ---------------------------------------------------------------- PLY

namespace {

struct PlyType {
  const char* name;
  const char* alias;
  int size;
  bool is_float;
  bool is_signed;
};

constexpr PlyType kPlyTypes[] = {
    {"char", "int8", 1, false, true},     {"uchar", "uint8", 1, false, false}, {"short", "int16", 2, false, true},
    {"ushort", "uint16", 2, false, false}, {"int", "int32", 4, false, true},   {"uint", "uint32", 4, false, false},
    {"float", "float32", 4, true, true},  {"double", "float64", 8, true, true},
};

const PlyType* ply_type(const std::string& name) {
  for (const auto& t : kPlyTypes)
    if (name == t.name || name == t.alias) return &t;
  return nullptr;
}

struct PlyProperty {
  std::string name;
  const PlyType* type = nullptr;   // value type (list items for lists)
  const PlyType* count = nullptr;  // list count type; null for scalars
};

struct PlyElement {
  std::string name;
  unsigned long long count = 0;
  std::vector<PlyProperty> properties;
  int line = 0;
  const PlyProperty* find(const std::string& n) const {
    for (const auto& p : properties)
      if (p.name == n) return &p;
    return nullptr;
  }
};

enum class PlyEncoding { Ascii, LittleEndian, BigEndian };

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // byte offset of the data
  int body_line = 0;     // line number of the data's first line
};

PlyHeader parse_ply_header(const std::string& path, const std::string& data) {
  PlyHeader header;
  std::size_t pos = 0;
  int number = 0;
  bool ended = false;
  while (pos < data.size() && !ended) {
    std::size_t eol = data.find('\n', pos);
    if (eol == std::string::npos) eol = data.size();
    const std::string line = data.substr(pos, eol - pos);
    // A last line without '\n' ends at the end of the data, not one past it
    // (found by the ply fuzzer: the body offset overran the file).
    pos = eol < data.size() ? eol + 1 : data.size();
    ++number;
    const auto t = split(line);
    if (number == 1) {
      if (t.empty() || t[0] != "ply") throw InputError("not a PLY file (the first line must be 'ply')", path, 1);
      continue;
    }
    if (number == 2) {
      if (t.size() < 3 || t[0] != "format")
        throw InputError("malformed PLY format line (expected 'format ascii|binary_little_endian|binary_big_endian 1.0')",
                         path, 2);
      if (t[1] == "ascii") header.encoding = PlyEncoding::Ascii;
      else if (t[1] == "binary_little_endian") header.encoding = PlyEncoding::LittleEndian;
      else if (t[1] == "binary_big_endian") header.encoding = PlyEncoding::BigEndian;
      else throw InputError("unknown PLY format " + quoted(t[1]), path, 2);
      continue;
    }
    if (t.empty()) throw InputError("empty line in PLY header", path, number);
    if (t[0] == "element") {
      long long count = -1;
      if (t.size() != 3 || !parse_integer(t[2], count) || count < 0)
        throw InputError("malformed PLY element line (expected 'element NAME COUNT')", path, number);
      header.elements.push_back({t[1], static_cast<unsigned long long>(count), {}, number});
    } else if (t[0] == "property") {
      if (header.elements.empty()) throw InputError("PLY property declared before any element", path, number);
      PlyProperty p;
      if (t.size() >= 2 && t[1] == "list") {
        if (t.size() != 5) throw InputError("malformed PLY list property (expected 'property list COUNT_TYPE TYPE NAME')", path, number);
        p.count = ply_type(t[2]);
        p.type = ply_type(t[3]);
        p.name = t[4];
        if (!p.count || p.count->is_float)
          throw InputError("PLY list count type " + quoted(t[2]) + " is not an integer type", path, number);
      } else {
        if (t.size() != 3) throw InputError("malformed PLY property (expected 'property TYPE NAME')", path, number);
        p.type = ply_type(t[1]);
        p.name = t[2];
      }
      if (!p.type) throw InputError("unknown PLY property type in " + quoted(line), path, number);
      header.elements.back().properties.push_back(p);
    } else if (t[0] == "end_header") {
      ended = true;
    }
    // comment, obj_info and unknown keywords are ignored, as CGAL does.
  }
  if (!ended) throw InputError("PLY header has no 'end_header' line", path);
  header.body = pos;
  header.body_line = number + 1;
  for (const auto& e : header.elements)
    if (e.count > 0 && e.properties.empty())
      throw InputError("PLY element '" + e.name + "' has no properties", path, e.line);
  return header;
}

// Walks the body: every item of every element, checking that each value is
// there (and, for ASCII, is a number of the declared type) and that every
// list's length fits in what is left of the file.
class PlyBodyWalker {
 public:
  PlyBodyWalker(const std::string& path, const std::string& data, const PlyHeader& header)
      : path_(path), data_(data), header_(header), pos_(header.body), line_(header.body_line) {}

  void walk() {
    for (const auto& e : header_.elements)
      for (unsigned long long item = 0; item < e.count; ++item)
        for (const auto& p : e.properties) {
          if (p.count) {
            const long long n = read_integer(*p.count, e, item, p.name + " (list length)");
            if (n < 0) fail(e, item, "list '" + p.name + "' has negative length " + std::to_string(n));
            if (static_cast<unsigned long long>(n) > remaining())
              fail(e, item, "list '" + p.name + "' has length " + std::to_string(n) + ", more than the file holds");
            for (long long k = 0; k < n; ++k) read_value(*p.type, e, item, p.name);
          } else {
            read_value(*p.type, e, item, p.name);
          }
        }
  }

 private:
  std::size_t remaining() const { return data_.size() - pos_; }

  [[noreturn]] void fail(const PlyElement& e, unsigned long long item, const std::string& what) const {
    const std::string where = "PLY element '" + e.name + "' item " + std::to_string(item) + ": ";
    if (header_.encoding == PlyEncoding::Ascii) throw InputError(where + what, path_, line_);
    throw InputError(where + what + " (at byte " + std::to_string(pos_) + ")", path_);
  }

  std::string next_token(const PlyElement& e, unsigned long long item, const std::string& name) {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= data_.size()) fail(e, item, "file ends before property '" + name + "' (truncated file?)");
    const std::size_t begin = pos_;
    while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    return data_.substr(begin, pos_ - begin);
  }

  void need_bytes(int size, const PlyElement& e, unsigned long long item, const std::string& name) {
    if (remaining() < static_cast<std::size_t>(size))
      fail(e, item, "file ends inside property '" + name + "' (truncated file?)");
  }

  long long read_integer(const PlyType& type, const PlyElement& e, unsigned long long item, const std::string& name) {
    if (header_.encoding == PlyEncoding::Ascii) {
      const std::string token = next_token(e, item, name);
      long long v = 0;
      if (!parse_integer(token, v)) fail(e, item, "property '" + name + "': " + quoted(token) + " is not a whole number");
      return v;
    }
    need_bytes(type.size, e, item, name);
    unsigned char bytes[8] = {};
    for (int k = 0; k < type.size; ++k) {
      const int at = header_.encoding == PlyEncoding::LittleEndian ? k : type.size - 1 - k;
      bytes[k] = static_cast<unsigned char>(data_[pos_ + static_cast<std::size_t>(at)]);
    }
    pos_ += static_cast<std::size_t>(type.size);
    std::uint64_t u = 0;
    for (int k = type.size - 1; k >= 0; --k) u = (u << 8) | bytes[k];
    if (type.is_signed && type.size < 8 && (u >> (8 * type.size - 1)) != 0) return static_cast<long long>(u) - (1LL << (8 * type.size));
    return static_cast<long long>(u);
  }

  void read_value(const PlyType& type, const PlyElement& e, unsigned long long item, const std::string& name) {
    if (header_.encoding != PlyEncoding::Ascii) {
      need_bytes(type.size, e, item, name);
      pos_ += static_cast<std::size_t>(type.size);
      return;
    }
    const std::string token = next_token(e, item, name);
    if (type.is_float) {
      double v = 0;
      if (!parse_finite(token, v) || (type.size == 4 && std::abs(v) > std::numeric_limits<float>::max()))
        fail(e, item, "property '" + name + "': " + quoted(token) + " is not a finite " + type.name);
      return;
    }
    long long v = 0;
    if (!parse_integer(token, v)) fail(e, item, "property '" + name + "': " + quoted(token) + " is not a whole number");
    const long long lo = type.is_signed ? -(1LL << (8 * type.size - 1)) : 0;
    const long long hi = type.is_signed ? (1LL << (8 * type.size - 1)) - 1 : (1LL << (8 * type.size)) - 1;
    if (v < lo || v > hi)
      fail(e, item, "property '" + name + "': " + token + " is out of range for " + type.name);
  }

  const std::string& path_;
  const std::string& data_;
  const PlyHeader& header_;
  std::size_t pos_;
  int line_;
};

}  // namespace

bool check_ply_file(const std::string& path) {
  const std::string data = read_all(path);
  if (data.empty()) throw InputError("empty PLY file", path);
  const PlyHeader header = parse_ply_header(path, data);
  bool float_coordinates = false;
  for (const auto& e : header.elements) {
    if (e.name == "vertex" || e.name == "vertices") {
      for (const char* axis : {"x", "y", "z"}) {
        const PlyProperty* p = e.find(axis);
        if (!p || p->count || !p->type->is_float)
          throw InputError(std::string("PLY element '") + e.name + "' needs a float or double property '" + axis + "'",
                           path, e.line);
        if (p->type->size == 4) float_coordinates = true;
      }
    } else if (e.name == "face" || e.name == "faces") {
      // CGAL looks for vertex_indices, then vertex_index, as a list of int or uint.
      const PlyProperty* p = e.find("vertex_indices");
      if (!p) p = e.find("vertex_index");
      if (!p || !p->count || p->type->is_float || p->type->size != 4)
        throw InputError("PLY element '" + e.name +
                             "' needs a list property vertex_indices (or vertex_index) of int or uint",
                         path, e.line);
    }
  }
  PlyBodyWalker(path, data, header).walk();
  return float_coordinates;
}

// ---------------------------------------------------------------- STL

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
          throw InputError("facet has " + std::to_string(vertices) +
                               " vertices (expected 3: STL holds triangles only)",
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
    throw InputError("not an STL file: it does not start with 'solid' and is too short (" + std::to_string(data.size()) +
                         " bytes) for binary STL's 84-byte header",
                     path);
  throw InputError("binary STL header says " + std::to_string(n) + " triangles, which take " +
                       std::to_string(84 + 50 * static_cast<std::uint64_t>(n)) + " bytes, but the file has " +
                       std::to_string(data.size()) + " bytes (truncated or corrupt file)",
                   path);
}


// ---------------------------------------------------------------- OBJ

void check_obj_file(const std::string& path) {
  // The statements CGAL 5.5's OBJ reader accepts and ignores.
  static const char* const kIgnored[] = {
      "vt", "vn", "vp", "bevel", "lod", "ctech", "c_interp", "usemap", "usemtl", "stech", "d_interp", "mtllib",
      "shadow_obj", "trace_obj", "o", "g", "s", "p", "cstype", "deg", "step", "bmat", "con", "curv", "curv2", "surf",
      "parm", "trim", "hole", "scrv", "sp", "end", "surf_1", "q0_1", "q1_1", "curv2d_1", "surf_2", "q0_2", "q1_2",
      "curv2d_2", "bsp", "bzp", "cdc", "cdp", "res"};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open mesh file", path);
  std::string line;
  int number = 0;
  long long vertices = 0;
  long long faces = 0;
  struct FaceRef {
    long long index;
    int line;
  };
  std::vector<FaceRef> positive;  // checked against the final vertex count
  while (std::getline(in, line)) {
    ++number;
    const auto t = split(line);
    if (t.empty() || t[0][0] == '#') continue;
    if (t[0] == "v") {
      double x = 0;
      if (t.size() < 4) throw InputError("vertex line needs x y z", path, number);
      for (std::size_t k = 1; k <= 3; ++k)
        if (!parse_finite(t[k], x)) throw InputError("vertex coordinate " + quoted(t[k]) + " is not a finite number", path, number);
      ++vertices;
    } else if (t[0] == "f") {
      ++faces;
      for (std::size_t k = 1; k < t.size(); ++k) {
        long long index = 0;
        if (t[k][0] == '#') break;  // a comment after the corners
        const std::string lead = t[k].substr(0, t[k].find('/'));
        // CGAL stops reading a face at a token it cannot parse and keeps the
        // corners before it: a silently different face, so reject it here.
        if (!parse_integer(lead, index)) {
          if (!lead.empty() && lead.find_first_not_of("0123456789+-") == std::string::npos)
            throw InputError("face index " + quoted(lead) + " is out of range", path, number);
          throw InputError("face corner " + quoted(t[k]) + " is not a vertex index (expected i, i/t, i//n or i/t/n)",
                           path, number);
        }
        if (index == 0) throw InputError("face index 0 (OBJ indices start at 1)", path, number);
        if (index < 0 && vertices + index < 0)
          throw InputError("relative face index " + std::to_string(index) + " refers before the first vertex", path, number);
        if (index > 0) positive.push_back({index, number});
      }
    } else {
      bool known = false;
      for (const char* k : kIgnored) known = known || t[0] == k;
      if (!known) throw InputError("unrecognized OBJ statement " + quoted(t[0]), path, number);
    }
  }
  if (vertices == 0) throw InputError("OBJ file has no vertices", path);
  if (faces == 0) throw InputError("OBJ file has no faces", path);
  for (const auto& ref : positive)
    if (ref.index > vertices)
      throw InputError("face index " + std::to_string(ref.index) + " is out of range (the file has " +
                           std::to_string(vertices) + " vertices, numbered from 1)",
                       path, ref.line);
}

}  // namespace rrrt::geometry::detail

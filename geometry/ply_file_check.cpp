// check_ply_file (mesh_file_checks.h): the header (ply_header.h), the
// vertex and face properties CGAL needs, then every value of the body.
#include "geometry/mesh_file_checks.h"

#include "geometry/input_error.h"
#include "geometry/mesh_file_text.h"
#include "geometry/ply_header.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>

namespace rrrt::geometry::detail {

namespace {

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
      if (!parse_integer(token, v))
        fail(e, item, "property '" + name + "': " + quoted(token) + " is not a whole number");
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
    if (type.is_signed && type.size < 8 && (u >> (8 * type.size - 1)) != 0)
      return static_cast<long long>(u) - (1LL << (8 * type.size));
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
    if (v < lo || v > hi) fail(e, item, "property '" + name + "': " + token + " is out of range for " + type.name);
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
        throw InputError(
            "PLY element '" + e.name + "' needs a list property vertex_indices (or vertex_index) of int or uint", path,
            e.line);
    }
  }
  PlyBodyWalker(path, data, header).walk();
  return float_coordinates;
}

}  // namespace rrrt::geometry::detail

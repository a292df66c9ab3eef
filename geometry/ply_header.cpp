#include "geometry/ply_header.h"

#include "geometry/input_error.h"
#include "geometry/mesh_file_text.h"

namespace rrrt::geometry::detail {

namespace {

constexpr PlyType kPlyTypes[] = {
    {"char", "int8", 1, false, true},      {"uchar", "uint8", 1, false, false},  {"short", "int16", 2, false, true},
    {"ushort", "uint16", 2, false, false}, {"int", "int32", 4, false, true},     {"uint", "uint32", 4, false, false},
    {"float", "float32", 4, true, true},   {"double", "float64", 8, true, true},
};

const PlyType* ply_type(const std::string& name) {
  for (const auto& t : kPlyTypes)
    if (name == t.name || name == t.alias) return &t;
  return nullptr;
}

// A "property TYPE NAME" or "property list COUNT_TYPE TYPE NAME" line
// (`t` its tokens, `number` its line number).
PlyProperty parse_ply_property(const std::vector<std::string>& t, const std::string& line, const std::string& path,
                               int number) {
  PlyProperty p;
  if (t.size() >= 2 && t[1] == "list") {
    if (t.size() != 5)
      throw InputError("malformed PLY list property (expected 'property list COUNT_TYPE TYPE NAME')", path, number);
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
  return p;
}

}  // namespace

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
        throw InputError(
            "malformed PLY format line (expected 'format ascii|binary_little_endian|binary_big_endian 1.0')", path, 2);
      if (t[1] == "ascii")
        header.encoding = PlyEncoding::Ascii;
      else if (t[1] == "binary_little_endian")
        header.encoding = PlyEncoding::LittleEndian;
      else if (t[1] == "binary_big_endian")
        header.encoding = PlyEncoding::BigEndian;
      else
        throw InputError("unknown PLY format " + quoted(t[1]), path, 2);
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
      header.elements.back().properties.push_back(parse_ply_property(t, line, path, number));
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

}  // namespace rrrt::geometry::detail

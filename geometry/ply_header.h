#pragma once
// The header of a PLY file as check_ply_file (mesh_file_checks.h) reads it:
// the encoding and the declared elements with their properties and types.
// Internal to geometry/.
#include <cstddef>
#include <string>
#include <vector>

namespace rrrt::geometry::detail {

/// A PLY value type (name and alias: "int" / "int32", ...).
struct PlyType {
  const char* name;
  const char* alias;
  int size;
  bool is_float;
  bool is_signed;
};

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

/// Parses the header of the PLY file `data` (read from `path`, which error
/// messages name); throws InputError for a malformed header, a property
/// before any element, an unknown type, a non-integer list count type or an
/// element with items but no properties.
PlyHeader parse_ply_header(const std::string& path, const std::string& data);

}  // namespace rrrt::geometry::detail

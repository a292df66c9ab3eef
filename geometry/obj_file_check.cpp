// check_obj_file (mesh_file_checks.h): OBJ statements line by line, as
// CGAL's reader takes them.
#include "geometry/mesh_file_checks.h"

#include "geometry/input_error.h"
#include "geometry/mesh_file_text.h"

#include <fstream>
#include <vector>

namespace rrrt::geometry::detail {

void check_obj_file(const std::string& path) {
  // The statements CGAL 5.5's OBJ reader accepts and ignores.
  static const char* const kIgnored[] = {
      "vt",     "vn",       "vp",     "bevel",      "lod",       "ctech",  "c_interp", "usemap", "usemtl",
      "stech",  "d_interp", "mtllib", "shadow_obj", "trace_obj", "o",      "g",        "s",      "p",
      "cstype", "deg",      "step",   "bmat",       "con",       "curv",   "curv2",    "surf",   "parm",
      "trim",   "hole",     "scrv",   "sp",         "end",       "surf_1", "q0_1",     "q1_1",   "curv2d_1",
      "surf_2", "q0_2",     "q1_2",   "curv2d_2",   "bsp",       "bzp",    "cdc",      "cdp",    "res"};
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
        if (!parse_finite(t[k], x))
          throw InputError("vertex coordinate " + quoted(t[k]) + " is not a finite number", path, number);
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
          throw InputError("relative face index " + std::to_string(index) + " refers before the first vertex", path,
                           number);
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

#pragma once
// Structural checks of mesh files, run before CGAL's readers see them.
//
// CGAL 5.5's readers trust their input in ways that bad files exploit: an OFF
// header count or a face size of -1 becomes a huge allocation, a PLY property
// declared before any element or of an integer type where a coordinate is
// expected is dereferenced through a null pointer, a binary STL with NaN
// coordinates breaks the std::map that merges its points, and an error comes
// back as a bare `false`. These checks walk the file's structure (no
// coordinates are kept) and throw InputError naming the file, the line (or
// byte offset) and what was expected, so that CGAL only ever reads files it
// handles correctly. Internal to geometry/mesh_io.cpp. One file per format
// (off_, ply_, stl_, obj_file_check.cpp), over mesh_file_text.h.
#include <string>

namespace rrrt::geometry::detail {

/// Plain ASCII OFF: "OFF", then "nv nf ne", nv vertex lines with 3 finite
/// numbers (more values are ignored), nf face lines "k i1 .. ik" with k >= 3
/// and indices in [0, nv) (trailing values such as colours are ignored).
/// Rejects the OFF variants CGAL mishandles (COFF, NOFF, STOFF, 4OFF, nOFF,
/// BINARY).
void check_off_file(const std::string& path);

/// PLY header and body structure. Returns true when the coordinates are
/// 32-bit floats (x, y, z declared float).
bool check_ply_file(const std::string& path);

/// STL. Binary (its size is 84 + 50 x its triangle count, as CGAL also
/// accepts it): finite vertex coordinates. ASCII (starts with "solid" and is
/// not binary-consistent): facets of exactly three "vertex x y z" with finite
/// numbers, closed by "endfacet", and an "endsolid" (CGAL reports a truncated
/// ASCII file shorter than 80 bytes as an empty success). Anything else is
/// rejected. Returns true when the file is binary.
bool check_stl_file(const std::string& path);

/// OBJ, line by line as CGAL reads it: only statements CGAL accepts, vertex
/// lines with 3 finite numbers, face indices that are not 0 and in range
/// (CGAL takes index 0 for a relative index, accepts one past the end and
/// reports only `false`), at least one vertex and one face.
void check_obj_file(const std::string& path);

}  // namespace rrrt::geometry::detail

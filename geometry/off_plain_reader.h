#pragma once
// A one-pass reader for the common layout of ASCII OFF files, internal to
// geometry/mesh_io.cpp.
//
// Most OFF files (every exporter's, rrrt's own write_mesh) are laid out one
// record a line: "OFF", the counts, a line of three numbers per vertex and a
// line "k i1 .. ik" per face, no comments, no blank lines, nothing after the
// last face. For those, reading the bytes once with fast_float's number
// parser gives the soup CGAL's reader gives (both round decimals correctly
// to the nearest double) in a fraction of the time. Anything else (comments,
// extra values on a line, a number or count out of the ordinary, an error
// of any kind) is left to the structural check and CGAL's reader, which
// accept or reject it with their exact messages: this reader never
// reports an error itself.
#include "geometry/mesh.h"
#include "geometry/mesh_io.h"

#include <string>

namespace rrrt::geometry::detail {

/// Reads `bytes` (the content of OFF file `path`) into `mesh` and the
/// polygon counts of `info` when the file has the plain layout above and
/// is valid; returns false, leaving both unspecified, otherwise.
bool read_plain_off(const std::string& bytes, const std::string& path, TriangleMesh& mesh, MeshReadInfo& info);

}  // namespace rrrt::geometry::detail

#pragma once
// The tree file format: what `rrrt plan --tree-out` writes, `rrrt render --tree` reads.
#include "render/tree_drawing.h"

#include <iosfwd>
#include <string>

namespace rrrt::render {

/// Tree files: text, one node per line, comma-separated (CSV).
///
///     # rrrt tree v1                               <- optional comment lines
///     id,parent,tag,time,x,y,z,qx,qy,qz,qw         <- the header, exactly these names
///     0,-1,0,0,1.5,2,0.25,0,0,0,1
///     1,0,2,0.0132,1.62,2.01,0.3,0,0,0.0871557,0.996195
///
/// - Lines starting with '#' and blank lines are ignored anywhere; the first
///   other line is the header. Fields may be separated by commas (with
///   optional spaces) or by whitespace alone.
/// - id: the node's index, 0, 1, 2, ... in file order (no gaps).
/// - parent: -1 for a root (several roots are allowed, e.g. the two trees
///   of a bidirectional planner), else the id of an EARLIER node.
/// - tag: an integer, how the planner made the node: 0 free sample (also
///   roots), 1 contact configuration q_c, 2 retracted configuration q_d,
///   3 vertex enhancement; other values are kept and drawn as "other".
/// - time: seconds since the planner started when the node was added, >= 0.
/// - x y z qx qy qz qw: the robot's pose in the world frame (the same
///   convention as OMPL .path files: position, then a unit quaternion with
///   the scalar last), |q| within 1e-6 of 1.
/// Numbers are C-locale decimals; written with 17 significant digits so
/// reading gives back the same doubles.
///
/// Throws InputError naming the file, the line and what was expected: a
/// missing or wrong header, a wrong field count, a non-number, a non-finite
/// value, an id out of sequence, a parent that is not -1 or an earlier id, a
/// negative time, a non-unit quaternion.
TreeDrawing read_tree_file(const std::string& path);
/// The same from a stream; `name` is used in error messages.
TreeDrawing read_tree(std::istream& in, const std::string& name);

/// Writes `tree` in the format above, atomically (a temporary file renamed
/// into place; no partial file on failure). Throws InputError when the file
/// cannot be written, std::invalid_argument when `tree` breaks the
/// invariants of TreeDrawing.
void write_tree_file(const TreeDrawing& tree, const std::string& path);
void write_tree(const TreeDrawing& tree, std::ostream& out);

}  // namespace rrrt::render

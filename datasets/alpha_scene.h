#pragma once
// The alpha puzzle benchmark (Zhang & Manocha 2008, Fig. 9; Tables I, II).
#include "datasets/scene_generator.h"

namespace rrrt::datasets {

/// Generator "alpha": two interlocked alpha-shaped tubes to be separated.
///
/// Geometry (scene units). Each piece is the same tube (radius 0.5, a
/// 12-gon, 42 segments: 1,028 triangles; paper: 1,044 each) swept along an
/// "alpha": two straight strands crossing at X with a vertical offset, joined
/// on one side by a loop of radius Rl:
/// - the upper strand runs at z = +h along (cos 25deg, -sin 25deg), the lower
///   strand at z = -h along (cos 25deg, sin 25deg); both pass over X = origin
///   and run on 1.8 beyond it (the tails);
/// - the loop is a 230-degree circular arc tangent to both strands, whose
///   height ramps smoothly (h cos(pi t)) from +h to -h.
/// The obstacle piece lies with X at the world origin. The robot piece (its
/// body frame: the bounding-box centre of the same tube) hangs in a vertical
/// plane with its loop around the obstacle's lower strand (the rod), between
/// the obstacle's loop and the crossing; its own crossing hangs below. One
/// world file holds the obstacle piece.
///
/// Narrow passage and its clearance: to come apart, the robot's loop must
/// slide along the rod, under the upper strand at the crossing, and off the
/// rod's end (or take an equally tight way). `clearance` c sets both gaps of
/// that tunnel. The sweep is a chain of prisms mitred at its rings (dpsi:
/// the loop's sampling step): Rl = (1 + c) / cos(dpsi / 2) puts the loop's
/// inner prism faces c from the rod (radius 0.5), and h = (Rl + 0.5 /
/// cos(dpsi / 2) + 0.5 + c) / 2 leaves c between the loop's top mitre vertex
/// and the upper strand's lowest edge (its 12-gon has a vertex straight
/// down). These are the smallest gaps; depending on how the 12-gons face
/// each other the gap elsewhere is up to 0.5 (1 - cos 15deg) = 0.017 per
/// surface larger.
///
/// Parameter: clearance in [0.01, 0.3], default 0.05 (the community's alpha
/// puzzles, as in OMPL.app's alpha-1.0 / alpha-1.5, likewise differ by
/// clearance).
/// Start: interlocked, the robot's loop round the rod between the obstacle's
/// loop and the crossing. Goal: behind the obstacle's loop on the rod's axis
/// line, turned 90 degrees about it (the straight motion collides). The
/// witness slides the robot along the rod, under the crossing and off the
/// rod's end, then carries it round the obstacle to the goal.
SceneGenerator alpha_scene_generator();

}  // namespace rrrt::datasets

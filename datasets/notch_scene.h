#pragma once
// The notch benchmark (Zhang & Manocha 2008, Fig. 6; Tables I, II, IV).
#include "datasets/scene_generator.h"

namespace rrrt::datasets {

/// Generator "notch": a G-shaped plate must cross a wall of three
/// notch-shaped blocks through one of their corridors.
///
/// Geometry (scene units; world z up, the robot travels along y):
/// - Robot: a "G" (an 8-vertex C-like outline with a heavy lower bar, in a
///   3 x 3 box) extruded to thickness 1, all scaled by `scale`: 28 triangles
///   (the paper's count). Body frame: centred on its bounding box, outline in
///   the x-y plane, thickness along z.
/// - Obstacles: three blocks, each 4.6 wide (x), 2 deep (y), 7 tall (z), with
///   a notch cut from the top: a corridor 1 wide (x), 4.5 deep (z from 2.5
///   to 7), through the whole block (y). Neighbouring blocks are 0.8 apart
///   (the paper's false passages). Each block is the boundary of a grid of
///   cells: 264 triangles, 792 together (paper: 756). The world file holds
///   the three blocks as one soup (their union; nothing merged).
/// - Bounds keep the robot's origin at least its radius (2.18 at scale 1)
///   inside the wall's x extent, above z = 0 and below the block tops, so
///   the only ways through the wall are the three corridors and the two
///   gaps.
///
/// Narrow passages and their clearance: in a corridor the plate (thickness
/// `scale`) stands upright with its thickness across the corridor:
/// clearance (1 - scale) / 2 per side (0.025 at the paper's 0.95; 0.1 at
/// 0.80), exact (all faces are axis-aligned planes). The plate's tilt is
/// limited to about (1 - scale) / 2.85 rad. The gaps are false passages:
/// 0.8 < thickness for every scale above 0.80; at exactly 0.80 the plate
/// would touch both sides (touching counts as collision).
///
/// Parameter: scale in [0.80, 0.95] (the paper's Table IV), default 0.95.
/// Start: in front of the wall (y = -5.5) lying flat; goal: behind it
/// (y = +5.5), lying flat and turned 90 degrees. The witness stands the plate
/// up in front of the middle corridor, slides it through along y and lays
/// it down behind the wall.
SceneGenerator notch_scene_generator();

}  // namespace rrrt::datasets

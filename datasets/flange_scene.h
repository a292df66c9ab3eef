#pragma once
// The flange benchmark (Zhang & Manocha 2008, Fig. 8; Tables I, II).
#include "datasets/scene_generator.h"

namespace rrrt::datasets {

/// Generator "flange": a pipe elbow slides out of the bore of a flange.
///
/// Geometry (scene units; the bore axis is world z):
/// - Obstacle: a weld-neck flange: a plate (radius 3.6, 0.8 thick, eight
///   bolt holes of radius 0.3 on a 2.6 circle) with a hub (outer radius 1.6)
///   rising to z = 3, and a bore of radius 1 through both. A closed mesh
///   with 96 facets around the bore: 5,504 triangles (paper: 5,306).
/// - Robot: a 90-degree pipe elbow: a straight leg 4 long, a bend of
///   centreline radius 2, a short leg 1.5 long, wall 0.2 thick, 32 facets
///   around: 3,584 triangles (paper: 3,525). Body frame: the elbow's
///   bounding-box centre, the long leg along z, the bend toward +x.
///
/// Narrow passage and its clearance: the long leg sits 2.6 deep in the bore;
/// with the pipe coaxial its outer wall is `clearance` from the bore's
/// facets all round (the pipe's vertices face the bore's vertices, and its
/// outer radius is 1 - clearance / cos(pi / 96)). Tilt is limited to about
/// 2 clearance / 2.6 rad while the leg is deep in the bore.
///
/// Parameter: clearance in [0.01, 0.2], the narrowness; default
/// kPaperClearance (0.025, the notch's per-side clearance: the paper states
/// none for the flange). The passage is 2.6 deep (the leg's insertion), and
/// the leg must stay coaxial within the tilt above all along it.
/// Start: inserted. Goal: beside the flange, turned 90 degrees about y.
/// The witness slides the elbow straight up out of the bore, lifts it clear
/// and swings it over to the goal.
SceneGenerator flange_scene_generator();

}  // namespace rrrt::datasets

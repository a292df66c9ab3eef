#pragma once
// The torus benchmark (Zhang & Manocha 2008, Fig. 7; Tables I, II).
#include "datasets/scene_generator.h"

namespace rrrt::datasets {

/// Generator "torus": an L-shaped plate passes from below to above through
/// two interlinked tori.
///
/// Geometry (scene units):
/// - Robot: an L (two arms 2 long, bars 0.5 wide) extruded to thickness 0.3:
///   20 triangles (the paper's count). Body frame: centred on its bounding
///   box, outline in the x-y plane, thickness along z.
/// - Obstacles: torus A in the plane z = 0 around the z axis, torus B in the
///   plane y = 0 around the line (x = R, z = 0), so each passes through the
///   other's centre like two chain links. Minor radius 1; major radius R is
///   derived from the clearance (about 2.6 at the default). Each is a
///   72 x 20 grid of quads: 2,880 triangles, 5,760 together (the paper's
///   count). One world file holds both (their soup union).
/// - The only way up is through A's hole, which B's tube splits into an
///   annulus between B (radius 1 around the z axis) and A's inner rim
///   (R - 1): the bounds keep every robot point inside A's outer rim.
///
/// Narrow passage and its clearance: the plate crosses the annulus standing
/// in its tangent plane on the -x side of B, turned so its narrowest width
/// ((2 + 0.5) / sqrt 2 = 1.77) runs along the annulus. Its inner face is
/// `clearance` from B's tube; its outer corners are `clearance` from A's
/// faceted inner rim (R is chosen so: R - 1 = (outer corner radius +
/// clearance) / cos(pi / 72)). The mesh gaps are at least `clearance` (B's
/// outer side and A's tube in the minor direction facet inward); at A's rim
/// vertices the gap is up to 0.002 larger.
///
/// Parameter: clearance in [0.01, 0.2], the narrowness (how far the plate
/// can shift and turn in the passage); default kPaperClearance (0.025, the notch's per-side clearance: the
/// paper states none for the torus). The annulus is tight only where the
/// round rims are nearest (near z = 0), so the passage is short along the
/// motion whatever the clearance.
/// Start: below both tori (z = -5); goal: above (z = +5), in other
/// orientations. The witness turns the plate into the passage orientation
/// below the tori, rises straight through the annulus, and turns it into
/// the goal orientation above.
SceneGenerator torus_scene_generator();

}  // namespace rrrt::datasets

#pragma once
// What the renderer draws: plain structs in world coordinates, nothing about
// planners (render/planning_figure.h turns planner data into this).
#include "geometry/mesh.h"
#include "render/color.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace rrrt::render {

/// One placed copy of a triangle soup. Several instances may share one mesh
/// (the robot at start, at goal and as ghosts along a path); the renderer
/// processes each distinct mesh once.
///
/// Shading: one normal per face from its corner order, lit on both sides
/// (two-sided lighting), so soups of any orientation look right. Zero-area
/// triangles cover no pixels and are skipped.
struct MeshInstance {
  std::shared_ptr<const geometry::TriangleMesh> mesh;
  /// Mesh frame -> world, a rigid transform (Pose::matrix()); any affine
  /// matrix works (normals are renormalised).
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  /// Surface colour; a < 1 makes the instance translucent (drawn after all
  /// opaque geometry with depth writes off, unsorted; lines and points are
  /// drawn over it, see RenderScene).
  Color color = palette::obstacle;
  /// Draw feature edges (boundary, non-manifold and crease edges, see
  /// crease_angle_deg) as lines: the look of a technical drawing.
  bool outline = false;
  Color outline_color = palette::outline;
  float outline_width_px = 1.f;  ///< output-image pixels
  /// An edge shared by two faces is a crease when their normals (with the
  /// second face's orientation made consistent with the first's across the
  /// edge) differ by more than this angle.
  double crease_angle_deg = 35.0;
};

/// A connected polyline (points in world coordinates), with round joins.
struct Polyline {
  std::vector<Eigen::Vector3d> points;
  Color color = palette::path;
  float width_px = 2.f;  ///< output-image pixels
  /// Drawn over everything, ignoring depth; otherwise hidden where opaque
  /// surfaces are in front.
  bool on_top = false;
};

/// Independent segments (a tree's edges), optionally one colour per segment.
struct Segments {
  std::vector<Eigen::Vector3d> endpoints;  ///< 2 per segment: a0 b0 a1 b1 ...
  std::vector<Color> colors;               ///< one per segment, or empty: all `color`
  Color color = palette::tree_edge;
  float width_px = 1.f;
  bool on_top = false;
};

/// Round dots (tree nodes), optionally one colour per point.
struct Points {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Color> colors;  ///< one per point, or empty: all `color`
  Color color = palette::tree_node;
  float size_px = 4.f;  ///< diameter in output-image pixels
  bool on_top = false;
};

/// Small orthogonal frames: from each origin, three segments along the
/// columns of `rotation`, `size` long (world units), coloured x red, y green,
/// z blue (the paper's Figure 6 draws node orientations this way).
struct Frames {
  struct Frame {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< columns: the frame's axes in world
    double size = 1.0;                                       ///< axis length, world units
  };
  std::vector<Frame> frames;
  Color x_color = palette::axis_x;
  Color y_color = palette::axis_y;
  Color z_color = palette::axis_z;
  float width_px = 1.f;
  bool on_top = false;
};

/// Everything in one figure, in world coordinates.
///
/// Draw order: opaque meshes; mesh outlines; translucent meshes (no depth
/// writes); lines, segments, frames and points, depth-tested against the
/// opaque surfaces only (so they stay vivid inside translucent ghosts and
/// obstacles); last, everything marked on_top, over everything.
struct RenderScene {
  std::vector<MeshInstance> meshes;
  std::vector<Polyline> polylines;
  std::vector<Segments> segments;
  std::vector<Points> points;
  std::vector<Frames> frames;

  bool empty() const {
    return meshes.empty() && polylines.empty() && segments.empty() && points.empty() && frames.empty();
  }
};

/// Every world point the scene draws: transformed mesh vertices (those used
/// by triangles), polyline, segment and point positions, frame origins and
/// axis tips. Used to fit the camera.
std::vector<Eigen::Vector3d> scene_points(const RenderScene& scene);

}  // namespace rrrt::render

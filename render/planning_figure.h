#pragma once
// Planner data -> RenderScene: obstacles, robot at start and goal, a path
// with robot ghosts along it, a tree in the style of the paper's Figure 6.
#include "geometry/mesh.h"
#include "geometry/pose.h"
#include "render/color.h"
#include "render/render_scene.h"
#include "render/tree_drawing.h"

#include <memory>
#include <optional>
#include <vector>

namespace rrrt::render {

/// How tree nodes (and their parent edges) are coloured.
enum class TreeColoring {
  kUniform,  ///< nodes palette::tree_node, edges palette::tree_edge
  kTag,      ///< by tag: free near black, contact orange, retracted purple, enhancement blue, other grey
  kTime,     ///< by insertion time, viridis from the earliest (dark blue) to the latest (yellow)
  /// By PlanningFigureData::node_values (e.g. each node's distance to
  /// contact), viridis from the smallest to the largest finite value;
  /// non-finite values grey.
  kValue,
};

/// The looks of a planning figure; every default is a choice for print.
struct FigureStyle {
  Color obstacle = palette::obstacle;
  bool translucent_obstacles = false;  ///< see through the obstacles (the passage shows)
  float obstacle_alpha = 0.35f;        ///< used when translucent_obstacles
  bool outline = true;                 ///< feature edges on obstacles and robots
  Color start = palette::start;
  Color goal = palette::goal;

  Color path = palette::path;
  float path_width_px = 2.5f;
  /// Robot copies along the path, evenly spaced by swept length (not
  /// counting start and goal, which are always drawn).
  int ghosts = 6;
  Color ghost = palette::ghost;
  Color robot = palette::ghost;  ///< the robot at PlanningFigureData::robot (an animation's moving robot), opaque
  float ghost_alpha = 0.55f;     ///< ghosts are translucent below 1
  /// Draw the path over everything. Off by default: opaque obstacles and the
  /// start and goal robots hide it where they are in front, while it shows
  /// over translucent ghosts and obstacles (see RenderScene's draw order).
  bool path_on_top = false;

  TreeColoring tree_coloring = TreeColoring::kTag;
  float node_size_px = 3.5f;
  float tree_edge_width_px = 1.f;
  bool node_frames = true;  ///< an RGB frame at every node (the node's orientation)
  /// Length of the node frames' axes, world units. Default: 0.2 x the robot's
  /// bounding radius (its largest vertex distance from the body origin).
  std::optional<double> frame_size;
  float frame_width_px = 1.f;
};

/// What to draw. The robot mesh is in its body frame (poses map it to the
/// world; its reference point, drawn as the path's polyline and the tree's
/// node positions, is the body origin, as in OMPL); obstacles are in the
/// world frame.
struct PlanningFigureData {
  std::optional<geometry::Pose> start;
  std::optional<geometry::Pose> goal;
  std::vector<geometry::Pose> path;  ///< empty: no path
  /// The robot at one more pose, drawn opaque in FigureStyle::robot: the
  /// moving robot of an animation frame (`rrrt render --robot-at`).
  std::optional<geometry::Pose> robot;
  std::optional<TreeDrawing> tree;  ///< no tree: none drawn
  /// One value per tree node for TreeColoring::kValue (any unit).
  std::vector<double> node_values;
};

/// A figure's meshes in shared storage: the frames of a video drawn over
/// the same FigureMeshes share their meshes, which render_sequence then
/// compiles once.
struct FigureMeshes {
  std::shared_ptr<const geometry::TriangleMesh> robot;  ///< body frame, not null
  std::vector<std::shared_ptr<const geometry::TriangleMesh>> obstacles;
};

/// Copies the meshes once into shared storage.
FigureMeshes share_meshes(const geometry::TriangleMesh& robot, const std::vector<geometry::TriangleMesh>& obstacles);

/// Builds the figure's RenderScene over shared meshes (see below).
RenderScene planning_figure(const FigureMeshes& meshes, const PlanningFigureData& data, const FigureStyle& style = {});

/// Builds the figure's RenderScene. The meshes are copied once into shared
/// storage: the robot's instances (start, goal, ghosts) share one copy.
/// Throws std::invalid_argument when a tree breaks TreeDrawing's invariants
/// (a parent that is not -1 or an earlier node), or for TreeColoring::kValue
/// without one node value per node.
RenderScene planning_figure(const geometry::TriangleMesh& robot, const std::vector<geometry::TriangleMesh>& obstacles,
                            const PlanningFigureData& data, const FigureStyle& style = {});

/// `count` poses along `path`, evenly spaced by swept length, excluding the
/// end points: at fractions i / (count + 1), i = 1..count, of the total length,
/// where a segment's length is its translation plus its rotation angle times
/// `radius` (an upper bound of how far any robot point within `radius` of the
/// origin moves: DISP's cheap bound). Translation interpolates linearly,
/// rotation by slerp (the local planner's motion). Empty for fewer than 2
/// poses or count <= 0.
std::vector<geometry::Pose> poses_along_path(const std::vector<geometry::Pose>& path, int count, double radius);

/// The pose at length `s` along `path`, where cumulative[i] is the length
/// from path[0] to path[i] (one per pose, nondecreasing, cumulative[0] = 0,
/// in any unit): within the segment holding s, the translation
/// interpolates linearly and the rotation by slerp at the fraction of that
/// segment's length (the local planner's motion). s is clamped to the
/// ends. Throws std::invalid_argument for an empty path or a cumulative
/// list of another size.
geometry::Pose pose_at_length(const std::vector<geometry::Pose>& path, const std::vector<double>& cumulative, double s);

/// Largest distance of a robot vertex (used by triangles) from the body origin.
double bounding_radius(const geometry::TriangleMesh& robot);

}  // namespace rrrt::render

#include "render/planning_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace rrrt::render {

namespace {

Color tag_color(int tag) {
  switch (tag) {
    case kTagFreeSample: return palette::tag_free;
    case kTagContact: return palette::tag_contact;
    case kTagRetracted: return palette::tag_retracted;
    case kTagEnhancement: return palette::tag_enhancement;
    default: return palette::tag_other;
  }
}

MeshInstance instance(const std::shared_ptr<const geometry::TriangleMesh>& mesh, const Eigen::Matrix4d& transform,
                      const Color& color, bool outline) {
  MeshInstance m;
  m.mesh = mesh;
  m.transform = transform;
  m.color = color;
  m.outline = outline;
  return m;
}

/// Maps finite values in [lo, hi] to [0, 1] (0 when all are equal).
struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double unit(double v) const { return hi > lo ? (v - lo) / (hi - lo) : 0.0; }
};

void add_tree(RenderScene& scene, const TreeDrawing& tree, const std::vector<double>& values, const FigureStyle& style,
              double frame_size) {
  const auto& nodes = tree.nodes;
  if (style.tree_coloring == TreeColoring::kValue && values.size() != nodes.size())
    throw std::invalid_argument("planning_figure: colouring by value needs one value per tree node (" +
                                std::to_string(values.size()) + " values for " + std::to_string(nodes.size()) +
                                " nodes)");
  Range times, range;
  for (const auto& n : nodes) times.add(n.time);
  for (double v : values) range.add(v);
  auto node_color = [&](std::size_t i) {
    switch (style.tree_coloring) {
      case TreeColoring::kTag: return tag_color(nodes[i].tag);
      case TreeColoring::kTime: return viridis(times.unit(nodes[i].time));
      case TreeColoring::kValue: return std::isfinite(values[i]) ? viridis(range.unit(values[i])) : palette::tag_other;
      case TreeColoring::kUniform: break;
    }
    return palette::tree_node;
  };

  Segments edges;
  edges.width_px = style.tree_edge_width_px;
  Points points;
  points.size_px = style.node_size_px;
  Frames frames;
  frames.width_px = style.frame_width_px;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& n = nodes[i];
    if (n.parent < -1 || n.parent >= static_cast<int>(i))
      throw std::invalid_argument("planning_figure: tree node " + std::to_string(i) + " has parent " +
                                  std::to_string(n.parent) + " (expected -1 or an earlier node)");
    const Color c = node_color(i);
    points.positions.push_back(n.pose.translation);
    points.colors.push_back(c);
    if (n.parent >= 0) {
      edges.endpoints.push_back(nodes[static_cast<std::size_t>(n.parent)].pose.translation);
      edges.endpoints.push_back(n.pose.translation);
      // Graded colourings shade edges too (by the child); otherwise edges
      // stay neutral so the node colours read.
      const bool graded = style.tree_coloring == TreeColoring::kTime || style.tree_coloring == TreeColoring::kValue;
      edges.colors.push_back(graded ? c.mix(palette::white, 0.25f) : palette::tree_edge);
    }
    if (style.node_frames)
      frames.frames.push_back({n.pose.translation, n.pose.rotation.toRotationMatrix(), frame_size});
  }
  // Order: edges under frames under dots (later sets draw over earlier at equal depth).
  scene.segments.push_back(std::move(edges));
  if (style.node_frames) scene.frames.push_back(std::move(frames));
  scene.points.push_back(std::move(points));
}

}  // namespace

double bounding_radius(const geometry::TriangleMesh& robot) {
  double r = 0;
  const auto nv = static_cast<int>(robot.vertices.size());
  for (const auto& t : robot.triangles)
    for (int k : t)
      if (k >= 0 && k < nv) r = std::max(r, robot.vertices[static_cast<std::size_t>(k)].norm());
  return r;
}

geometry::Pose pose_at_length(const std::vector<geometry::Pose>& path, const std::vector<double>& cumulative,
                              double s) {
  if (path.empty() || cumulative.size() != path.size())
    throw std::invalid_argument("pose_at_length: one cumulative length per pose is needed");
  if (path.size() == 1 || !(s > cumulative.front())) return path.front();
  if (s >= cumulative.back()) return path.back();
  std::size_t seg =
      static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin());
  seg = std::clamp<std::size_t>(seg, 1, path.size() - 1);
  const double len = cumulative[seg] - cumulative[seg - 1];
  const double t = len > 0 ? (s - cumulative[seg - 1]) / len : 0.0;
  const geometry::Pose& a = path[seg - 1];
  const geometry::Pose& b = path[seg];
  return geometry::Pose(a.translation + t * (b.translation - a.translation),
                        a.rotation.slerp(t, b.rotation).normalized());
}

std::vector<geometry::Pose> poses_along_path(const std::vector<geometry::Pose>& path, int count, double radius) {
  std::vector<geometry::Pose> out;
  if (path.size() < 2 || count <= 0) return out;
  std::vector<double> cumulative(1, 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i].translation - path[i - 1].translation).norm() +
                       radius * geometry::Pose::rotation_angle_between(path[i - 1], path[i]);
    cumulative.push_back(cumulative.back() + len);
  }
  const double total = cumulative.back();
  for (int g = 1; g <= count; ++g) {
    // A path that does not move: all ghosts at the start.
    out.push_back(total > 0 ? pose_at_length(path, cumulative, total * g / (count + 1)) : path.front());
  }
  return out;
}

FigureMeshes share_meshes(const geometry::TriangleMesh& robot, const std::vector<geometry::TriangleMesh>& obstacles) {
  FigureMeshes out;
  out.robot = std::make_shared<const geometry::TriangleMesh>(robot);
  for (const auto& o : obstacles) out.obstacles.push_back(std::make_shared<const geometry::TriangleMesh>(o));
  return out;
}

RenderScene planning_figure(const geometry::TriangleMesh& robot, const std::vector<geometry::TriangleMesh>& obstacles,
                            const PlanningFigureData& data, const FigureStyle& style) {
  return planning_figure(share_meshes(robot, obstacles), data, style);
}

RenderScene planning_figure(const FigureMeshes& meshes, const PlanningFigureData& data, const FigureStyle& style) {
  if (!meshes.robot) throw std::invalid_argument("planning_figure: no robot mesh");
  RenderScene scene;
  const Color obstacle_color =
      style.translucent_obstacles ? style.obstacle.with_alpha(style.obstacle_alpha) : style.obstacle;
  for (const auto& o : meshes.obstacles)
    scene.meshes.push_back(instance(o, Eigen::Matrix4d::Identity(), obstacle_color, style.outline));

  const auto& robot_mesh = meshes.robot;
  const double radius = bounding_radius(*robot_mesh);
  if (data.start) scene.meshes.push_back(instance(robot_mesh, data.start->matrix(), style.start, style.outline));
  if (data.goal) scene.meshes.push_back(instance(robot_mesh, data.goal->matrix(), style.goal, style.outline));
  if (data.robot) scene.meshes.push_back(instance(robot_mesh, data.robot->matrix(), style.robot, style.outline));

  if (!data.path.empty()) {
    for (const auto& pose : poses_along_path(data.path, style.ghosts, radius))
      scene.meshes.push_back(instance(robot_mesh, pose.matrix(), style.ghost.with_alpha(style.ghost_alpha),
                                      style.outline && style.ghost_alpha >= 1.f));
    Polyline line;
    for (const auto& pose : data.path) line.points.push_back(pose.translation);
    line.color = style.path;
    line.width_px = style.path_width_px;
    line.on_top = style.path_on_top;
    scene.polylines.push_back(std::move(line));
  }

  if (data.tree && !data.tree->nodes.empty()) {
    const double frame_size = style.frame_size.value_or(radius > 0 ? 0.2 * radius : 1.0);
    add_tree(scene, *data.tree, data.node_values, style, frame_size);
  }
  return scene;
}

}  // namespace rrrt::render

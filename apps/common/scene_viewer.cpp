#include "common/scene_viewer.h"

#include "common/animation.h"
#include "common/figure_options.h"
#include "common/viewer/embedded_files.h"

#include "geometry/atomic_file.h"

#include <cstdint>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rrrt::app {

namespace {

std::string base64(const void* bytes, std::size_t size) {
  static const char* const alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* in = static_cast<const std::uint8_t*>(bytes);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t a = in[i], b = i + 1 < size ? in[i + 1] : 0u, c = i + 2 < size ? in[i + 2] : 0u;
    const std::uint32_t v = a << 16 | b << 8 | c;
    out += alphabet[v >> 18 & 63];
    out += alphabet[v >> 12 & 63];
    out += i + 1 < size ? alphabet[v >> 6 & 63] : '=';
    out += i + 2 < size ? alphabet[v & 63] : '=';
  }
  return out;
}

/// A JSON string: a typed array's bytes, base64 (x86 and ARM are little-endian, as the page reads them).
template <typename T>
std::string packed(const std::vector<T>& values) {
  return "\"" + base64(values.data(), values.size() * sizeof(T)) + "\"";
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == '<' || c == '>' || c == '&') {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string html_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

void append_triangles(std::vector<float>& out, const geometry::TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles)
    for (const int corner : t)
      for (int k = 0; k < 3; ++k) out.push_back(static_cast<float>(mesh.vertices[static_cast<std::size_t>(corner)][k]));
}

std::string pose_json(const geometry::Pose& p) {
  return "[" + number(p.translation.x()) + "," + number(p.translation.y()) + "," + number(p.translation.z()) + "," +
         number(p.rotation.x()) + "," + number(p.rotation.y()) + "," + number(p.rotation.z()) + "," +
         number(p.rotation.w()) + "]";
}

std::string tree_json(const render::TreeDrawing& tree) {
  std::vector<float> positions;
  std::vector<std::int32_t> parents, tags;
  for (const auto& n : tree.nodes) {
    for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(n.pose.translation[k]));
    parents.push_back(n.parent);
    tags.push_back(n.tag);
  }
  return "{\"positions\":" + packed(positions) + ",\"parents\":" + packed(parents) + ",\"tags\":" + packed(tags) + "}";
}

/// The JSON block the page reads (apps/common/viewer/viewer.js).
std::string scene_json(const datasets::Problem& problem, const geometry::Scene& scene,
                       const render::PlanningFigureData& data, const ViewerOptions& options) {
  std::vector<float> obstacles, robot;
  std::size_t triangles = scene.robot.num_triangles();
  for (const auto& o : scene.obstacles) {
    append_triangles(obstacles, o);
    triangles += o.num_triangles();
  }
  append_triangles(robot, scene.robot);
  render::FigureStyle style;
  style.ghosts = 0;
  style.node_frames = false;
  const auto box = figure_content_box(scene, data, style, data.path);
  const geometry::Bounds3 bounds = box.value_or(problem.bounds);
  std::ostringstream j;
  j << "{\"name\":" << json_string(problem.name) << ",\"triangles\":" << triangles;
  j << ",\"up\":[" << number(options.up.x()) << "," << number(options.up.y()) << "," << number(options.up.z()) << "]";
  j << ",\"camera\":{\"azimuth\":" << number(options.azimuth_deg) << ",\"elevation\":" << number(options.elevation_deg)
    << ",\"fov\":" << number(options.fov_deg) << "},\"play_seconds\":" << number(options.play_seconds)
    << ",\"translucent\":" << (options.translucent ? "true" : "false");
  j << ",\"bounds\":[" << number(bounds.min.x()) << "," << number(bounds.min.y()) << "," << number(bounds.min.z())
    << "," << number(bounds.max.x()) << "," << number(bounds.max.y()) << "," << number(bounds.max.z()) << "]";
  if (!obstacles.empty()) j << ",\"obstacles\":" << packed(obstacles);
  j << ",\"robot\":" << packed(robot);
  j << ",\"start\":" << pose_json(data.start.value_or(problem.start));
  j << ",\"goal\":" << pose_json(data.goal.value_or(problem.goal));
  if (!data.path.empty()) {
    std::vector<float> path, lengths;
    for (const auto& p : data.path)
      for (const double v : {p.translation.x(), p.translation.y(), p.translation.z(), p.rotation.x(), p.rotation.y(),
                             p.rotation.z(), p.rotation.w()})
        path.push_back(static_cast<float>(v));
    for (const double s : cumulative_disp(scene.robot, data.path)) lengths.push_back(static_cast<float>(s));
    j << ",\"path\":" << packed(path) << ",\"path_length\":" << packed(lengths);
  }
  if (data.tree && !data.tree->nodes.empty()) j << ",\"tree\":" << tree_json(*data.tree);
  j << "}";
  return j.str();
}

/// `text` with every `@KEY@` of `values` replaced, in one pass (a value's
/// own text is never searched for keys).
std::string fill(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t from = 0;
  for (;;) {
    const auto at = text.find("@RRRT_", from);
    const auto end = at == std::string::npos ? at : text.find('@', at + 1);
    if (end == std::string::npos) break;
    const auto value = values.find(text.substr(at + 1, end - at - 1));
    if (value == values.end()) throw std::logic_error("viewer template: unknown key " + text.substr(at, end - at + 1));
    out.append(text, from, at - from);
    out += value->second;
    from = end + 1;
  }
  return out.append(text, from, std::string::npos);
}

}  // namespace

std::string scene_viewer_html(const datasets::Problem& problem, const geometry::Scene& scene,
                              const render::PlanningFigureData& data, const ViewerOptions& options) {
  return fill(embedded::viewer_html(), {{"RRRT_TITLE", html_text(problem.name)},
                                        {"RRRT_SCENE", scene_json(problem, scene, data, options)},
                                        {"RRRT_THREE_JS", embedded::three_js()},
                                        {"RRRT_ORBIT_CONTROLS", embedded::orbit_controls()},
                                        {"RRRT_VIEWER_JS", embedded::viewer_js()}});
}

void write_scene_viewer(const std::string& html, const std::string& out) {
  write_file_atomically(out, html, "viewer page");
}

}  // namespace rrrt::app

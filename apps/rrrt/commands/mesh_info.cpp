// rrrt mesh-info FILE [--json]: what a mesh file holds and how healthy it is.
#include "rrrt/command.h"

#include "geometry/input_error.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_stats.h"

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

namespace rrrt::app {
namespace {

using geometry::MeshFormat;
using geometry::MeshReadInfo;
using geometry::MeshStats;

std::string num(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

std::string vec(const Eigen::Vector3d& v, int digits) {
  return "(" + num(v.x(), digits) + ", " + num(v.y(), digits) + ", " + num(v.z(), digits) + ")";
}

std::string list(const std::vector<int>& ids) {
  std::string out;
  for (int id : ids) out += (out.empty() ? "" : ", ") + std::to_string(id);
  return out;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string json_vec(const Eigen::Vector3d& v) {
  return "[" + num(v.x(), 17) + ", " + num(v.y(), 17) + ", " + num(v.z(), 17) + "]";
}

std::string json_ids(const std::vector<int>& ids) { return "[" + list(ids) + "]"; }

void print_text(const std::string& file, const MeshReadInfo& info, const MeshStats& s, std::ostream& out) {
  const auto row = [&out](const std::string& label, const std::string& value) {
    out << label;
    for (std::size_t pad = label.size(); pad < 24; ++pad) out << ' ';
    out << value << "\n";
  };
  out << "mesh: " << file << "\n";
  std::string format = to_string(info.format);
  if (info.format == MeshFormat::Collada) format += " (assimp)";
  format += info.float_coordinates ? "; 32-bit float coordinates: exact only to float precision"
                                   : "; coordinates read as doubles";
  row("format:", format);
  row("vertices:", std::to_string(s.vertices) + " (" + std::to_string(s.distinct_points) + " distinct points, " +
                       std::to_string(s.unreferenced_vertices) + " unreferenced)");
  std::string triangles = std::to_string(s.triangles);
  if (info.polygons_triangulated > 0)
    triangles += " (from " + std::to_string(info.polygons) + " faces; " + std::to_string(info.polygons_triangulated) +
                 " polygons fan-triangulated)";
  row("triangles:", triangles);
  if (info.format == MeshFormat::Collada)
    row("skipped primitives:", std::to_string(info.skipped_primitives) + " lines/points (not part of the soup)");
  row("bounding box:", "min " + vec(s.bounds.min, 10) + "  max " + vec(s.bounds.max, 10));
  row("extent:", vec(s.bounds.extent(), 10));
  std::string degenerate = std::to_string(s.degenerate()) + " (repeated index " + std::to_string(s.repeated_index) +
                           ", repeated point " + std::to_string(s.repeated_point) + ", collinear " +
                           std::to_string(s.collinear) + ")";
  if (!s.degenerate_examples.empty()) degenerate += "; first: " + list(s.degenerate_examples);
  row("degenerate triangles:", degenerate);
  std::string duplicates =
      std::to_string(s.duplicate_triangles) + " (" + std::to_string(s.flipped_duplicates) + " flipped)";
  if (!s.duplicate_examples.empty()) duplicates += "; first: " + list(s.duplicate_examples);
  row("duplicate triangles:", duplicates);
  row("edges:", std::to_string(s.edges) + " (boundary " + std::to_string(s.boundary_edges) + ", non-manifold " +
                    std::to_string(s.non_manifold_edges) + ", inconsistently oriented " +
                    std::to_string(s.inconsistent_edges) + ")");
  std::string closed = s.closed ? "yes" : "no";
  if (!s.closed && s.duplicate_triangles > 0)
    closed += std::string(s.closed_without_duplicates ? " (but yes" : " (also no") + " without its " +
              std::to_string(s.duplicate_triangles) + " duplicate triangles)";
  row("closed:", closed);
  row("consistently oriented:", s.consistently_oriented ? "yes" : "no");
  row("connected components:", std::to_string(s.components));
  if (info.format == geometry::MeshFormat::Collada) {
    row("vertex mean:", vec(info.vertex_mean, 10) + " over " + std::to_string(info.vertex_mean_count) +
                            " vertices (robot origin, OMPL.app's rule)");
    return;
  }
  row("vertex mean:",
      vec(info.vertex_mean, 10) + " over the file's " + std::to_string(info.vertex_mean_count) + " vertices");
  // OMPL.app (and rrrt, robot_origin = mean) centre a robot on the mean of
  // the vertices assimp imports, which is another mean for these formats.
  try {
    row("robot origin:", vec(geometry::ompl_app_robot_origin(file, info), 10) +
                             " (OMPL.app's rule: the mean of assimp's imported vertices)");
  } catch (const InputError& e) {
    row("robot origin:", std::string("unknown (") + e.what() + ")");
  }
}

// OMPL.app's robot origin (rrrt's robot_origin = mean), null when assimp
// cannot import the file.
std::string robot_origin_json(const std::string& file, const MeshReadInfo& info) {
  try {
    return json_vec(geometry::ompl_app_robot_origin(file, info));
  } catch (const InputError&) {
    return "null";
  }
}

void print_json(const std::string& file, const MeshReadInfo& info, const MeshStats& s, std::ostream& out) {
  out << "{\n"
      << "  \"file\": " << json_string(file) << ",\n"
      << "  \"format\": " << json_string(to_string(info.format)) << ",\n"
      << "  \"float_coordinates\": " << (info.float_coordinates ? "true" : "false") << ",\n"
      << "  \"vertices\": " << s.vertices << ",\n"
      << "  \"distinct_points\": " << s.distinct_points << ",\n"
      << "  \"unreferenced_vertices\": " << s.unreferenced_vertices << ",\n"
      << "  \"triangles\": " << s.triangles << ",\n"
      << "  \"faces\": " << info.polygons << ",\n"
      << "  \"polygons_triangulated\": " << info.polygons_triangulated << ",\n"
      << "  \"skipped_primitives\": " << info.skipped_primitives << ",\n"
      << "  \"bounds\": {\"min\": " << json_vec(s.bounds.min) << ", \"max\": " << json_vec(s.bounds.max) << "},\n"
      << "  \"degenerate_triangles\": {\"total\": " << s.degenerate() << ", \"repeated_index\": " << s.repeated_index
      << ", \"repeated_point\": " << s.repeated_point << ", \"collinear\": " << s.collinear
      << ", \"first\": " << json_ids(s.degenerate_examples) << "},\n"
      << "  \"duplicate_triangles\": {\"total\": " << s.duplicate_triangles << ", \"flipped\": " << s.flipped_duplicates
      << ", \"first\": " << json_ids(s.duplicate_examples) << "},\n"
      << "  \"edges\": {\"total\": " << s.edges << ", \"boundary\": " << s.boundary_edges
      << ", \"non_manifold\": " << s.non_manifold_edges << ", \"inconsistently_oriented\": " << s.inconsistent_edges
      << "},\n"
      << "  \"closed\": " << (s.closed ? "true" : "false") << ",\n"
      << "  \"closed_without_duplicates\": " << (s.closed_without_duplicates ? "true" : "false") << ",\n"
      << "  \"consistently_oriented\": " << (s.consistently_oriented ? "true" : "false") << ",\n"
      << "  \"components\": " << s.components << ",\n"
      << "  \"vertex_mean\": " << json_vec(info.vertex_mean) << ",\n"
      << "  \"vertex_mean_count\": " << info.vertex_mean_count << ",\n"
      << "  \"robot_origin\": " << robot_origin_json(file, info) << "\n"
      << "}\n";
}

int run(const Args& args) {
  const std::string file = args.single_positional("FILE");
  MeshReadInfo info;
  const geometry::TriangleMesh mesh = geometry::read_mesh(file, &info);
  const MeshStats stats = geometry::mesh_stats(mesh);
  if (args.has("--json"))
    print_json(file, info, stats, std::cout);
  else
    print_text(file, info, stats, std::cout);
  return 0;
}

const CommandRegistrar registrar({
    "mesh-info",
    "print a mesh's size, bounds, degenerate/duplicate triangles and topology",
    "FILE [--json]   (FILE: .off .obj .stl .ply .dae)",
    {{"--json", 0, "", "print JSON instead of text"}},
    run,
});

}  // namespace
}  // namespace rrrt::app

#pragma once
// Problem files in OMPL.app's format (an INI .cfg).
#include "geometry/mesh.h"
#include "geometry/pose.h"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rrrt::datasets {

/// A rigid-body planning problem, as read from an OMPL.app-style .cfg.
///
/// [problem]: robot, world (mesh paths, resolved relative to the .cfg),
/// start.x/y/z, start.theta (radians) with start.axis.x/y/z, goal likewise,
/// volume.min.x/y/z and volume.max.x/y/z (bounds of the robot's position).
/// Optional [benchmark] (time_limit, mem_limit, run_count) and [planner]
/// sections are kept. [planner] is OMPL.app's list of planner instances: its
/// keys may repeat ("rrt=" twice is two RRT instances, "rrt.range=10" sets
/// the latest one's option), kept in order in planner_entries; a repeated
/// key in any other section is refused. Extra [problem] keys OMPL.app
/// passes to its planners (sampler, longest_valid_segment_fraction, ...)
/// are kept in sections["problem"]. rrrt's own keys go in an [rrrt] section:
///   robot_origin = mean | mesh   where the robot's body frame origin is:
///     "mean" (default, OMPL.app's rule) shifts the robot mesh by minus
///     OMPL.app's robot center (the mean of the vertices assimp imports, for
///     every format; see load_scene); "mesh" keeps the mesh's own coordinates.
struct Problem {
  std::string file;        ///< the .cfg path as given
  std::string name;        ///< [problem] name, or the file's stem
  std::string robot_mesh;  ///< resolved path
  std::string world_mesh;  ///< resolved path
  geometry::Pose start;
  geometry::Pose goal;
  geometry::Bounds3 bounds;          ///< robot position bounds (world frame)
  std::optional<double> time_limit;  ///< [benchmark] time_limit, seconds
  std::string robot_origin = "mean";
  /// Every key as read, by section then key (for [planner] and our extras);
  /// for a repeated [planner] key, its last value.
  std::map<std::string, std::map<std::string, std::string>> sections;
  /// The [planner] section's (key, value) entries in file order, repeats
  /// included (what OMPL.app reads); written back in this order.
  std::vector<std::pair<std::string, std::string>> planner_entries;
};

/// Reads and validates a problem file. Throws InputError naming the file, the
/// line or key, and what was expected: a missing file or key, a non-numeric
/// or non-finite number, a zero rotation axis, volume.min > volume.max, a
/// mesh file that does not exist, a malformed line.
Problem read_problem(const std::string& path);

/// Writes a problem file (the same format) to `path`, atomically (a temporary
/// file renamed into place). Mesh paths are written as given.
void write_problem(const Problem& problem, const std::string& path);

}  // namespace rrrt::datasets

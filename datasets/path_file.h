#pragma once
// OMPL.app's .path files: one robot pose per line.
#include "geometry/pose.h"

#include <array>
#include <string>
#include <vector>

namespace rrrt::datasets {

/// A pose's quaternion may differ from unit length by at most this much
/// (| |q| - 1 | <= 1e-6); within it the quaternion is normalized, beyond it
/// the pose is rejected. OMPL writes unit quaternions to 17 digits (the
/// shared .path files are within 3e-16); 1e-6 admits hand-written values with
/// 7 or more correct digits and rejects a pose with a mistyped or missing
/// component.
constexpr double kQuaternionNormTolerance = 1e-6;

/// The pose x y z qx qy qz qw (OMPL's SE(3) order: position, then the
/// quaternion with w last). Throws InputError (no file named; callers add
/// it) for a non-finite value or a quaternion whose norm is off by more than
/// kQuaternionNormTolerance.
geometry::Pose pose_from_values(const std::array<double, 7>& values);

/// Reads an OMPL.app path file: one pose per line as 7 whitespace-separated
/// numbers "x y z qx qy qz qw" (what OMPL's PathGeometric::printAsMatrix
/// writes for SE(3)), positions in scene units, world frame of the robot's
/// body-frame origin (see load_scene). Blank lines and lines starting with
/// '#' are skipped; the last line needs no newline. Throws InputError naming
/// the file and line for a line without exactly 7 numbers, a non-finite
/// value, a non-unit quaternion (see kQuaternionNormTolerance), a missing or
/// unreadable file, or a file with no poses.
std::vector<geometry::Pose> read_path(const std::string& path);

/// Writes `poses` in the same format with 17 significant digits (so reading
/// back gives the same doubles), atomically (a temporary file beside `path`
/// renamed into place). Throws InputError if the file cannot be written.
void write_path(const std::vector<geometry::Pose>& poses, const std::string& path);

}  // namespace rrrt::datasets

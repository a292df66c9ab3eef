#include "datasets/path_file.h"

#include "geometry/atomic_file.h"
#include "geometry/input_error.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rrrt::datasets {
namespace fs = std::filesystem;

namespace {

const char* const kColumns[7] = {"x", "y", "z", "qx", "qy", "qz", "qw"};

std::string format_number(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

}  // namespace

geometry::Pose pose_from_values(const std::array<double, 7>& v) {
  for (int k = 0; k < 7; ++k)
    if (!std::isfinite(v[static_cast<std::size_t>(k)]))
      throw InputError(std::string("pose value ") + kColumns[k] + " is not finite");
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);  // Eigen's (w, x, y, z)
  const double norm = q.norm();
  if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance))
    throw InputError("quaternion (qx qy qz qw) = (" + format_number(v[3]) + " " + format_number(v[4]) + " " +
                     format_number(v[5]) + " " + format_number(v[6]) + ") has norm " + format_number(norm) +
                     " (expected 1 within 1e-6)");
  return geometry::Pose(Eigen::Vector3d(v[0], v[1], v[2]), q.normalized());
}

std::vector<geometry::Pose> read_path(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError("path file does not exist", path);
  std::ifstream in(path);
  if (!in) throw InputError("cannot open path file", path);
  std::vector<geometry::Pose> poses;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream tokens(line);
    std::vector<std::string> t;
    std::string token;
    while (tokens >> token) t.push_back(token);
    if (t.empty() || t[0][0] == '#') continue;
    if (t.size() != 7)
      throw InputError("expected 7 numbers (x y z qx qy qz qw), found " + std::to_string(t.size()) + " values", path,
                       number);
    std::array<double, 7> values{};
    for (std::size_t k = 0; k < 7; ++k) {
      const char* begin = t[k].c_str();
      char* end = nullptr;
      errno = 0;
      values[k] = std::strtod(begin, &end);
      // ERANGE also flags underflow (0 or a subnormal: a fine value); overflow
      // gives inf, rejected as not finite.
      if (end != begin + t[k].size() || !std::isfinite(values[k]))
        throw InputError(std::string("column ") + kColumns[k] + ": '" + t[k] + "' is not a finite number", path,
                         number);
    }
    try {
      poses.push_back(pose_from_values(values));
    } catch (const InputError& e) {
      throw InputError(e.what(), path, number);
    }
  }
  if (in.bad()) throw InputError("read error", path);
  if (poses.empty()) throw InputError("path file has no poses (expected lines 'x y z qx qy qz qw')", path);
  return poses;
}

void write_path(const std::vector<geometry::Pose>& poses, const std::string& path) {
  std::ostringstream out;
  for (const auto& p : poses) {
    const auto& t = p.translation;
    const auto& q = p.rotation;
    out << format_number(t.x()) << ' ' << format_number(t.y()) << ' ' << format_number(t.z()) << ' '
        << format_number(q.x()) << ' ' << format_number(q.y()) << ' ' << format_number(q.z()) << ' '
        << format_number(q.w()) << '\n';
  }
  write_file_atomically(path, out.str(), "path file");
}

}  // namespace rrrt::datasets

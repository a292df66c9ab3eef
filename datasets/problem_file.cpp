#include "datasets/problem_file.h"
#include "datasets/scene_generator.h"

#include "geometry/atomic_file.h"
#include "geometry/input_error.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <utility>
#include <vector>

namespace rrrt::datasets {
namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

struct RawValue {
  std::string text;
  int line = 0;
};
using RawSections = std::map<std::string, std::map<std::string, RawValue>>;
using RawEntries = std::vector<std::pair<std::string, RawValue>>;

// OMPL.app's [planner] section is a list, not a map: "rrtconnect=" adds a
// planner instance each time it appears, and "rrtconnect.range=100" sets an
// option of the latest one (OMPL.app's BenchmarkOptions). Its keys may
// repeat; every other section's may not (OMPL.app's declared [problem] and
// [benchmark] keys are single-valued there too).
constexpr const char* kListSection = "planner";

RawSections parse_ini(const std::string& path, RawEntries* list_entries) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open problem file", path);
  RawSections sections;
  std::string section;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#' || t[0] == ';') continue;
    if (t.front() == '[') {
      if (t.back() != ']' || t.size() < 3)
        throw InputError("malformed section header '" + t + "' (expected [name])", path, number);
      section = trim(t.substr(1, t.size() - 2));
      sections[section];
      continue;
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos) throw InputError("malformed line '" + t + "' (expected key = value)", path, number);
    if (section.empty()) throw InputError("key outside any [section]: '" + t + "'", path, number);
    const std::string key = trim(t.substr(0, eq));
    if (key.empty()) throw InputError("empty key in '" + t + "'", path, number);
    auto& slot = sections[section][key];
    if (section == kListSection) {
      slot = RawValue{trim(t.substr(eq + 1)), number};  // the map keeps the last value
      list_entries->emplace_back(key, slot);
      continue;
    }
    if (slot.line != 0)
      throw InputError(
          "key '" + key + "' given twice in [" + section + "] (first on line " + std::to_string(slot.line) + ")", path,
          number);
    slot = RawValue{trim(t.substr(eq + 1)), number};
  }
  if (in.bad()) throw InputError("read error", path);
  return sections;
}

class Reader {
 public:
  Reader(const std::string& path, const RawSections& sections) : path_(path), sections_(sections) {}

  const RawValue* find(const std::string& section, const std::string& key) const {
    auto s = sections_.find(section);
    if (s == sections_.end()) return nullptr;
    auto k = s->second.find(key);
    return k == s->second.end() ? nullptr : &k->second;
  }

  const RawValue& require(const std::string& section, const std::string& key) const {
    const RawValue* v = find(section, key);
    if (!v) throw InputError("missing key '" + key + "' in [" + section + "]", path_);
    return *v;
  }

  double number(const RawValue& v, const std::string& key) const {
    const char* begin = v.text.c_str();
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(begin, &end);
    if (v.text.empty() || end != begin + v.text.size())
      throw InputError("key '" + key + "': '" + v.text + "' is not a number", path_, v.line);
    // ERANGE on underflow gives 0 or a subnormal, a fine value; on overflow
    // +-HUGE_VAL, which must not pass as a number.
    if (errno == ERANGE && std::isinf(x))
      throw InputError("key '" + key + "': '" + v.text + "' is beyond the range of a double", path_, v.line);
    if (!std::isfinite(x))
      throw InputError("key '" + key + "': '" + v.text + "' is not a finite number", path_, v.line);
    return x;
  }

  double number(const std::string& section, const std::string& key) const { return number(require(section, key), key); }

  Eigen::Vector3d vector(const std::string& section, const std::string& prefix) const {
    return {number(section, prefix + ".x"), number(section, prefix + ".y"), number(section, prefix + ".z")};
  }

  geometry::Pose pose(const std::string& which) const {
    const Eigen::Vector3d t = vector("problem", which);
    const double theta = number("problem", which + ".theta");
    const Eigen::Vector3d axis = vector("problem", which + ".axis");
    if (axis.norm() == 0.0)
      throw InputError("key '" + which + ".axis': the rotation axis is zero (expected a non-zero vector)", path_,
                       require("problem", which + ".axis.x").line);
    return geometry::Pose::from_axis_angle(t, axis, theta);
  }

  std::string mesh(const std::string& key) const {
    const RawValue& v = require("problem", key);
    if (v.text.empty()) throw InputError("key '" + key + "' is empty (expected a mesh file)", path_, v.line);
    fs::path p(v.text);
    // Resolved against the .cfg's folder and normalized, so messages name
    // the mesh as "dir/mesh.obj", not "dir/sub/../mesh.obj".
    if (p.is_relative()) p = (fs::path(path_).parent_path() / p).lexically_normal();
    std::error_code ec;
    if (!fs::exists(p, ec))
      throw InputError("key '" + key + "': mesh file '" + p.string() + "' does not exist", path_, v.line);
    if (!fs::is_regular_file(p, ec))
      throw InputError("key '" + key + "': '" + p.string() + "' is not a regular file (expected a mesh file)", path_,
                       v.line);
    return p.string();
  }

 private:
  std::string path_;
  const RawSections& sections_;
};

// The keys of [rrrt]: robot_origin, and what `rrrt datasets generate`
// writes (the generator, its parameters, the narrow clearance, the witness).
std::vector<std::string> rrrt_keys() {
  std::vector<std::string> keys = {"robot_origin", "generator", "narrow_clearance", "witness"};
  for (const SceneGenerator& g : scene_generators())
    for (const auto& parameter : g.parameters)
      if (std::find(keys.begin(), keys.end(), parameter.name) == keys.end()) keys.push_back(parameter.name);
  return keys;
}

// [rrrt] is rrrt's own section: a key it does not know is a misspelling
// (robot_orign), which would otherwise be silently ignored.
void check_rrrt_keys(const RawSections& raw, const std::string& path) {
  const auto section = raw.find("rrrt");
  if (section == raw.end()) return;
  const std::vector<std::string> known = rrrt_keys();
  for (const auto& [key, value] : section->second) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError("unknown key '" + key + "' in [rrrt] (expected one of: " + list + ")", path, value.line);
  }
}

}  // namespace

Problem read_problem(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError("problem file does not exist", path);
  RawEntries planner_entries;
  const RawSections raw = parse_ini(path, &planner_entries);
  if (!raw.count("problem")) throw InputError("missing section [problem]", path);
  const Reader r(path, raw);

  Problem p;
  p.file = path;
  const RawValue* name = r.find("problem", "name");
  p.name = name && !name->text.empty() ? name->text : fs::path(path).stem().string();
  p.robot_mesh = r.mesh("robot");
  p.world_mesh = r.mesh("world");
  p.start = r.pose("start");
  p.goal = r.pose("goal");
  p.bounds.min = r.vector("problem", "volume.min");
  p.bounds.max = r.vector("problem", "volume.max");
  for (int k = 0; k < 3; ++k) {
    if (p.bounds.min[k] > p.bounds.max[k]) {
      const char axis = "xyz"[k];
      throw InputError(std::string("volume.min.") + axis + " > volume.max." + axis + " (expected min <= max)", path,
                       r.require("problem", std::string("volume.min.") + axis).line);
    }
  }
  if (const RawValue* t = r.find("benchmark", "time_limit")) {
    const double limit = r.number(*t, "time_limit");
    if (limit <= 0)
      throw InputError("key 'time_limit': " + t->text + " (expected a positive number of seconds)", path, t->line);
    p.time_limit = limit;
  }
  check_rrrt_keys(raw, path);
  if (const RawValue* o = r.find("rrrt", "robot_origin")) {
    if (o->text != "mean" && o->text != "mesh")
      throw InputError("key 'robot_origin': '" + o->text + "' (expected mean or mesh)", path, o->line);
    p.robot_origin = o->text;
  }
  for (const auto& [section, keys] : raw)
    for (const auto& [key, value] : keys) p.sections[section][key] = value.text;
  for (const auto& [key, value] : planner_entries) p.planner_entries.emplace_back(key, value.text);
  return p;
}

void write_problem(const Problem& problem, const std::string& path) {
  std::ostringstream out;
  out << std::setprecision(17);
  const auto axis_angle = [](const geometry::Pose& pose) {
    Eigen::AngleAxisd aa(pose.rotation);
    return std::make_pair(aa.axis(), aa.angle());
  };
  out << "[problem]\nname = " << problem.name << "\nrobot = " << problem.robot_mesh
      << "\nworld = " << problem.world_mesh << "\n";
  for (const auto& [which, pose] : {std::make_pair("start", problem.start), std::make_pair("goal", problem.goal)}) {
    const auto [axis, angle] = axis_angle(pose);
    const char* xyz[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) out << which << "." << xyz[k] << " = " << pose.translation[k] << "\n";
    out << which << ".theta = " << angle << "\n";
    for (int k = 0; k < 3; ++k) out << which << ".axis." << xyz[k] << " = " << axis[k] << "\n";
  }
  const char* xyz[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) out << "volume.min." << xyz[k] << " = " << problem.bounds.min[k] << "\n";
  for (int k = 0; k < 3; ++k) out << "volume.max." << xyz[k] << " = " << problem.bounds.max[k] << "\n";
  for (const auto& [section, keys] : problem.sections) {
    if (section == "problem") continue;
    out << "\n[" << section << "]\n";
    if (section == kListSection && !problem.planner_entries.empty()) {
      for (const auto& [key, value] : problem.planner_entries) out << key << " = " << value << "\n";
      continue;
    }
    for (const auto& [key, value] : keys) out << key << " = " << value << "\n";
  }
  write_file_atomically(path, out.str(), "problem file");
}

}  // namespace rrrt::datasets

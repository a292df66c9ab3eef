#include "datasets/scene_generator.h"

#include "datasets/alpha_scene.h"
#include "datasets/flange_scene.h"
#include "datasets/notch_scene.h"
#include "datasets/torus_scene.h"
#include "geometry/input_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace rrrt::datasets {
namespace fs = std::filesystem;

geometry::Scene GeneratedScene::scene() const {
  geometry::Scene s;
  s.robot = robot;
  s.obstacles = obstacles;
  return s;
}

std::size_t GeneratedScene::obstacle_triangles() const {
  std::size_t n = 0;
  for (const auto& o : obstacles) n += o.num_triangles();
  return n;
}

namespace {

std::string number_text(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string short_number(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace

SceneParams SceneGenerator::resolve(const SceneParams& given) const {
  SceneParams out;
  for (const auto& [key, value] : given) {
    auto spec = std::find_if(parameters.begin(), parameters.end(), [&](const SceneParameter& p) { return p.name == key; });
    if (spec == parameters.end()) {
      std::string known;
      for (const auto& p : parameters) known += (known.empty() ? "--" : ", --") + p.name;
      throw InputError("scene '" + name + "' has no parameter --" + key +
                       (known.empty() ? " (it takes none)" : " (expected " + known + ")"));
    }
    if (!std::isfinite(value) || value < spec->min_value || value > spec->max_value)
      throw InputError("scene '" + name + "': --" + key + " " + short_number(value) + " is out of range (expected " +
                       short_number(spec->min_value) + " to " + short_number(spec->max_value) + ")");
  }
  for (const auto& p : parameters) {
    auto it = given.find(p.name);
    out[p.name] = it == given.end() ? p.default_value : it->second;
  }
  return out;
}

GeneratedScene SceneGenerator::generate(const SceneParams& given) const {
  GeneratedScene scene = build(resolve(given));
  scene.name = name;
  return scene;
}

const std::vector<SceneGenerator>& scene_generators() {
  static const std::vector<SceneGenerator> all = {notch_scene_generator(), torus_scene_generator(),
                                                  flange_scene_generator(), alpha_scene_generator()};
  return all;
}

const SceneGenerator& scene_generator(const std::string& name) {
  for (const auto& g : scene_generators())
    if (g.name == name) return g;
  std::string known;
  for (const auto& g : scene_generators()) known += (known.empty() ? "" : ", ") + g.name;
  throw InputError("unknown scene '" + name + "' (expected one of: " + known + ")");
}

Problem scene_problem(const GeneratedScene& scene) {
  Problem p;
  p.name = scene.name;
  p.robot_mesh = scene.name + "_robot.obj";
  p.world_mesh = scene.name + "_env.obj";
  p.start = scene.start;
  p.goal = scene.goal;
  p.bounds = scene.bounds;
  p.robot_origin = "mesh";
  auto& rrrt = p.sections["rrrt"];
  rrrt["robot_origin"] = "mesh";
  rrrt["generator"] = scene.name;
  for (const auto& [key, value] : scene.parameters) rrrt[key] = number_text(value);
  rrrt["witness"] = scene.name + "-witness.path";
  if (!scene.passages.empty()) {
    double c = scene.passages.front().clearance;
    for (const auto& passage : scene.passages) c = std::min(c, passage.clearance);
    rrrt["narrow_clearance"] = number_text(c);
  }
  return p;
}

namespace {

// Minimal OBJ text: one "o" object per mesh, 1-based indices, %.17g so the
// doubles read back exactly. TODO(scenes): switch to geometry::write_mesh
// once the io branch lands it on main.
std::string obj_text(const std::vector<const geometry::TriangleMesh*>& meshes) {
  std::ostringstream out;
  out << "# rrrt procedural benchmark scene (datasets/scene_generator.cpp)\n";
  std::size_t offset = 1;
  for (const auto* mesh : meshes) {
    out << "o " << mesh->name << "\n";
    for (const auto& p : mesh->vertices)
      out << "v " << number_text(p.x()) << " " << number_text(p.y()) << " " << number_text(p.z()) << "\n";
    for (const auto& t : mesh->triangles)
      out << "f " << t[0] + offset << " " << t[1] + offset << " " << t[2] + offset << "\n";
    offset += mesh->vertices.size();
  }
  return out.str();
}

std::string path_text(const std::vector<geometry::Pose>& poses) {
  std::ostringstream out;
  for (const auto& pose : poses) {
    const auto& t = pose.translation;
    const auto& q = pose.rotation;
    out << number_text(t.x()) << " " << number_text(t.y()) << " " << number_text(t.z()) << " " << number_text(q.x())
        << " " << number_text(q.y()) << " " << number_text(q.z()) << " " << number_text(q.w()) << "\n";
  }
  return out.str();
}

// Removes staged files (and the folder if we made it) unless released.
class Staging {
 public:
  Staging(fs::path dir, bool created_dir) : dir_(std::move(dir)), created_dir_(created_dir) {}
  ~Staging() {
    if (released_) return;
    std::error_code ec;
    for (const auto& f : staged_) fs::remove(f, ec);
    if (created_dir_) fs::remove(dir_, ec);  // only if empty
  }
  void add(const fs::path& p) { staged_.push_back(p); }
  void release() { released_ = true; }

 private:
  fs::path dir_;
  bool created_dir_;
  bool released_ = false;
  std::vector<fs::path> staged_;
};

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError("cannot write file", path.string());
  out << text;
  out.flush();
  if (!out) throw InputError("write failed (disk full?)", path.string());
}

}  // namespace

SceneFiles write_scene(const GeneratedScene& scene, const std::string& dir) {
  if (dir.empty()) throw InputError("output folder is empty (expected --out DIR)");
  const fs::path folder(dir);
  std::error_code ec;
  bool created = false;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec)) throw InputError("output path exists and is not a folder", dir);
  } else {
    created = fs::create_directories(folder, ec);
    if (ec || !fs::is_directory(folder)) throw InputError("cannot create output folder: " + ec.message(), dir);
  }
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    if (created) fs::remove(folder, ec);
    throw InputError("output folder is not writable", dir);
  }

  const Problem problem = scene_problem(scene);
  SceneFiles files;
  files.problem = (folder / (scene.name + ".cfg")).string();
  files.robot = (folder / problem.robot_mesh).string();
  files.world = (folder / problem.world_mesh).string();
  files.witness = (folder / (scene.name + "-witness.path")).string();

  const std::string stage_suffix = ".stage-" + std::to_string(::getpid());
  Staging staging(folder, created);
  std::vector<std::pair<fs::path, fs::path>> moves;  // staged -> final
  const auto stage = [&](const std::string& final_path, const std::string& text) {
    const fs::path staged = final_path + stage_suffix;
    staging.add(staged);
    write_text(staged, text);
    moves.emplace_back(staged, final_path);
  };
  stage(files.robot, obj_text({&scene.robot}));
  std::vector<const geometry::TriangleMesh*> obstacles;
  for (const auto& o : scene.obstacles) obstacles.push_back(&o);
  stage(files.world, obj_text(obstacles));
  stage(files.witness, path_text(scene.witness));
  {
    const fs::path staged = files.problem + stage_suffix;
    staging.add(staged);
    staging.add(staged.string() + ".tmp");
    write_problem(problem, staged.string());  // itself atomic (.tmp + rename)
    moves.emplace_back(staged, files.problem);
  }
  for (const auto& [from, to] : moves) {
    fs::rename(from, to, ec);
    if (ec) throw InputError("cannot move file into place: " + ec.message(), to.string());
  }
  staging.release();
  return files;
}

}  // namespace rrrt::datasets

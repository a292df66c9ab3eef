#include "datasets/scene_generator.h"

#include "datasets/alpha_scene.h"
#include "datasets/flange_scene.h"
#include "datasets/notch_scene.h"
#include "datasets/path_file.h"
#include "datasets/torus_scene.h"
#include "geometry/input_error.h"
#include "geometry/mesh_io.h"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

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

// The shortest of %.15g, %.16g, %.17g that reads back as the same double.
std::string number_text(double x) {
  char buf[64];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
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
    // C++17 lambdas cannot capture a structured binding (clang rejects it).
    const std::string& wanted = key;
    auto spec =
        std::find_if(parameters.begin(), parameters.end(), [&](const SceneParameter& p) { return p.name == wanted; });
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

namespace {

// OMPL.app re-centres every robot on its own vertex mean as assimp imports it
// (geometry::ompl_app_robot_origin), and so does rrrt (robot_origin = mean).
// A generated robot is therefore moved to be centred there already, every
// pose moved with it (t += R c keeps each world placement), so that the
// re-centring of the written file is a float-rounding shift and the two
// programs put the robot in the same place. The position bounds grow by |c|
// a side: every old origin position is still inside.
void centre_on_ompl_app_origin(GeneratedScene& s) {
  // The float sum leaves a residue of float rounding (1e-6 of the flange's
  // size after one pass); a second pass on the shifted mesh shrinks it.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int pass = 0; pass < 2; ++pass) {
    const Eigen::Vector3d step = geometry::ompl_app_robot_origin(s.robot, geometry::MeshFormat::Obj);
    for (auto& v : s.robot.vertices) v -= step;
    c += step;
  }
  const auto move = [&c](geometry::Pose& p) { p.translation += p.rotation * c; };
  move(s.start);
  move(s.goal);
  for (auto& p : s.witness) move(p);
  for (auto& passage : s.passages) move(passage.pose);
  for (auto& blocked : s.blocked_poses) move(blocked.second);
  s.bounds.min.array() -= c.norm();
  s.bounds.max.array() += c.norm();
}

}  // namespace

GeneratedScene SceneGenerator::generate(const SceneParams& given) const {
  GeneratedScene scene = build(resolve(given));
  scene.name = name;
  if (scene.robot.name.empty()) scene.robot.name = name + "_robot";
  centre_on_ompl_app_origin(scene);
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
  p.robot_origin = "mean";
  auto& rrrt = p.sections["rrrt"];
  rrrt["robot_origin"] = "mean";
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

// A hidden folder inside the output folder that receives every file first;
// removed (with the output folder, if this run created it) unless committed.
class Staging {
 public:
  Staging(fs::path dir, fs::path stage, bool created_dir)
      : dir_(std::move(dir)), stage_(std::move(stage)), created_dir_(created_dir) {}
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;
  ~Staging() {
    std::error_code ec;
    fs::remove_all(stage_, ec);
    if (!committed_ && created_dir_) fs::remove(dir_, ec);  // only if empty
  }
  void commit() { committed_ = true; }

 private:
  fs::path dir_, stage_;
  bool created_dir_;
  bool committed_ = false;
};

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
  const fs::path stage = folder / (".rrrt-stage-" + scene.name + "-" + std::to_string(::getpid()));
  fs::remove_all(stage, ec);
  if (!fs::create_directory(stage, ec)) {
    if (created) fs::remove(folder, ec);
    throw InputError("cannot create a staging folder in the output folder: " + ec.message(), dir);
  }
  Staging staging(folder, stage, created);

  const Problem problem = scene_problem(scene);
  const std::string cfg = scene.name + ".cfg", path = scene.name + "-witness.path";
  geometry::TriangleMesh world;
  world.name = scene.name + "_env";
  for (const auto& o : scene.obstacles) geometry::append_mesh(world, o);
  geometry::write_mesh(scene.robot, (stage / problem.robot_mesh).string());
  geometry::write_mesh(world, (stage / problem.world_mesh).string());
  write_path(scene.witness, (stage / path).string());
  write_problem(problem, (stage / cfg).string());

  SceneFiles files;
  files.problem = (folder / cfg).string();
  files.robot = (folder / problem.robot_mesh).string();
  files.world = (folder / problem.world_mesh).string();
  files.witness = (folder / path).string();
  for (const std::string& name : {problem.robot_mesh, problem.world_mesh, path, cfg}) {
    fs::rename(stage / name, folder / name, ec);
    if (ec) throw InputError("cannot move file into place: " + ec.message(), (folder / name).string());
  }
  staging.commit();
  return files;
}

}  // namespace rrrt::datasets

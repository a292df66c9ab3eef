// The paper's procedural benchmark scenes: triangle counts, mesh quality,
// valid start/goal, witness paths certified by the exact backend, narrow
// passages that really are narrow, determinism, files, bad input.
#include "datasets/mesh_builders.h"
#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "datasets/scene_generator.h"
#include "geometry/collision_backend.h"
#include "geometry/input_error.h"
#include "geometry/mesh_io.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/scratch_dir.h"

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using rrrt::datasets::GeneratedScene;
using rrrt::datasets::SceneParams;
using rrrt::geometry::Pose;

namespace {

using rrrt::test::read_file;

const std::vector<std::string> kScenes = {"notch", "torus", "flange", "alpha"};

GeneratedScene generate(const std::string& name, const SceneParams& params = {}) {
  return rrrt::datasets::scene_generator(name).generate(params);
}

std::unique_ptr<rrrt::geometry::CollisionBackend> exact(const GeneratedScene& s) {
  return rrrt::geometry::make_collision_backend("cgal", s.scene());
}

Pose interpolate(const Pose& a, const Pose& b, double t) {
  return Pose(a.translation + t * (b.translation - a.translation), a.rotation.slerp(t, b.rotation).normalized());
}

double robot_radius(const GeneratedScene& s) {
  double r = 0;
  for (const auto& v : s.robot.vertices) r = std::max(r, v.norm());
  return r;
}

double smallest_clearance(const GeneratedScene& s) {
  double c = 1e300;
  for (const auto& p : s.passages) c = std::min(c, p.clearance);
  return c;
}

// Checks the witness at a DISP resolution: consecutive checked poses are at
// most `step` apart in DISP (|dt| + 2 sin(theta / 2) r_max bounds how far any
// robot point moves). Returns the number of colliding checks; counts checks.
int colliding_checks(const rrrt::geometry::CollisionBackend& backend, const GeneratedScene& s, double step,
                     int* checks) {
  const double r_max = robot_radius(s);
  int colliding = 0;
  for (std::size_t i = 0; i + 1 < s.witness.size(); ++i) {
    const Pose& a = s.witness[i];
    const Pose& b = s.witness[i + 1];
    const double theta = Pose::rotation_angle_between(a, b);
    const double bound = (b.translation - a.translation).norm() + 2 * std::sin(theta / 2) * r_max;
    const int n = std::max(1, static_cast<int>(std::ceil(bound / step)));
    for (int k = (i == 0 ? 0 : 1); k <= n; ++k) {
      ++*checks;
      if (backend.in_collision(interpolate(a, b, static_cast<double>(k) / n))) ++colliding;
    }
  }
  return colliding;
}

bool on_witness(const GeneratedScene& s, const Pose& pose) {
  for (std::size_t i = 0; i + 1 < s.witness.size(); ++i) {
    const Pose& a = s.witness[i];
    const Pose& b = s.witness[i + 1];
    const Eigen::Vector3d d = b.translation - a.translation;
    const double t = d.squaredNorm() > 0 ? (pose.translation - a.translation).dot(d) / d.squaredNorm() : 0;
    if (t < -1e-12 || t > 1 + 1e-12) continue;
    const Pose p = interpolate(a, b, std::clamp(t, 0.0, 1.0));
    if ((p.translation - pose.translation).norm() < 1e-9 && p.rotation.angularDistance(pose.rotation) < 1e-9)
      return true;
  }
  return false;
}

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / ("rrrt_scenes_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

TEST(Scenes, RegistryListsTheFourPaperBenchmarks) {
  std::vector<std::string> names;
  for (const auto& g : rrrt::datasets::scene_generators()) names.push_back(g.name);
  EXPECT_EQ(names, kScenes);
}

TEST(Scenes, TriangleCountsWithin25PercentOfThePaper) {
  for (const auto& g : rrrt::datasets::scene_generators()) {
    const GeneratedScene s = g.generate();
    const double robot = static_cast<double>(s.robot.num_triangles());
    const double obstacles = static_cast<double>(s.obstacle_triangles());
    EXPECT_LE(std::abs(robot - g.paper.robot_triangles), 0.25 * g.paper.robot_triangles) << g.name << ": " << robot;
    EXPECT_LE(std::abs(obstacles - g.paper.obstacle_triangles), 0.25 * g.paper.obstacle_triangles)
        << g.name << ": " << obstacles;
    EXPECT_EQ(static_cast<int>(s.obstacles.size()), g.paper.obstacle_count) << g.name;
  }
  // The paper's own counts where the construction allows them exactly.
  EXPECT_EQ(generate("notch").robot.num_triangles(), 28u);
  EXPECT_EQ(generate("torus").robot.num_triangles(), 20u);
  EXPECT_EQ(generate("torus").obstacle_triangles(), 5760u);
}

TEST(Scenes, MeshesAreFiniteClosedOutwardAndNonDegenerate) {
  for (const auto& g : rrrt::datasets::scene_generators()) {
    // Every parameter at its minimum, default and maximum.
    std::vector<SceneParams> variants = {{}};
    for (const auto& p : g.parameters) {
      variants.push_back({{p.name, p.min_value}});
      variants.push_back({{p.name, p.max_value}});
    }
    for (const auto& params : variants) {
      const GeneratedScene s = g.generate(params);
      std::vector<const rrrt::geometry::TriangleMesh*> meshes = {&s.robot};
      for (const auto& o : s.obstacles) meshes.push_back(&o);
      for (const auto* m : meshes) {
        const auto check = rrrt::datasets::check_mesh(*m);
        EXPECT_FALSE(m->empty()) << g.name << " " << m->name;
        EXPECT_TRUE(check.finite) << g.name << " " << m->name;
        EXPECT_TRUE(check.closed_oriented) << g.name << " " << m->name;
        EXPECT_EQ(check.degenerate_triangles, 0) << g.name << " " << m->name;
        EXPECT_GT(check.signed_volume, 0) << g.name << " " << m->name << " (outward orientation)";
      }
    }
  }
}

TEST(Scenes, StartGoalAndWitnessInsideBoundsAndStartGoalFree) {
  for (const auto& name : kScenes) {
    const GeneratedScene s = generate(name);
    ASSERT_GE(s.witness.size(), 2u) << name;
    EXPECT_TRUE(s.bounds.contains(s.start.translation)) << name;
    EXPECT_TRUE(s.bounds.contains(s.goal.translation)) << name;
    for (const auto& w : s.witness) EXPECT_TRUE(s.bounds.contains(w.translation)) << name;
    EXPECT_LT((s.witness.front().translation - s.start.translation).norm(), 1e-15) << name;
    EXPECT_LT((s.witness.back().translation - s.goal.translation).norm(), 1e-15) << name;
    const auto backend = exact(s);
    EXPECT_FALSE(backend->in_collision(s.start)) << name;
    EXPECT_FALSE(backend->in_collision(s.goal)) << name;
  }
}

// The certificate: no collision anywhere along the witness, checked at a
// DISP step of a quarter of the narrowest clearance.
TEST(Scenes, WitnessPathsAreCollisionFreeAtFineDispResolution) {
  for (const auto& name : kScenes) {
    const GeneratedScene s = generate(name);
    const auto backend = exact(s);
    int checks = 0;
    EXPECT_EQ(colliding_checks(*backend, s, smallest_clearance(s) / 4, &checks), 0) << name;
    EXPECT_GT(checks, 100) << name;
  }
}

TEST(Scenes, WitnessPathsStayFreeAtTheParameterLimits) {
  for (const auto& [name, params] : std::vector<std::pair<std::string, SceneParams>>{
           {"notch", {{"scale", 0.80}}},
           {"torus", {{"clearance", 0.01}}},
           {"torus", {{"clearance", 0.2}}},
           {"flange", {{"clearance", 0.01}}},
           {"flange", {{"clearance", 0.2}}},
           {"alpha", {{"clearance", 0.3}}},
       }) {
    const GeneratedScene s = generate(name, params);
    const auto backend = exact(s);
    int checks = 0;
    EXPECT_EQ(colliding_checks(*backend, s, smallest_clearance(s) / 2, &checks), 0) << name;
  }
}

TEST(Scenes, EveryNarrowPassageIsOnTheWitnessAndReallyNarrow) {
  for (const auto& name : kScenes) {
    const GeneratedScene s = generate(name);
    ASSERT_FALSE(s.passages.empty()) << name;
    const auto backend = exact(s);
    for (const auto& passage : s.passages) {
      EXPECT_TRUE(on_witness(s, passage.pose)) << name << ": " << passage.description;
      EXPECT_FALSE(backend->in_collision(passage.pose)) << name << ": " << passage.description;
      EXPECT_GT(passage.clearance, 0) << name;
      ASSERT_FALSE(passage.blocked_shifts.empty()) << name;
      for (const auto& shift : passage.blocked_shifts) {
        Pose moved = passage.pose;
        moved.translation += shift;
        EXPECT_TRUE(backend->in_collision(moved))
            << name << ": " << passage.description << ", shift " << shift.transpose();
      }
    }
  }
}

// The other side of the bracket: within the stated clearance the robot can
// move in every probed direction and stay free (so the gap there is at least
// the clearance, and at most the blocked shift).
TEST(Scenes, PassagesAreFreeWithinTheirStatedClearance) {
  for (const auto& name : kScenes) {
    for (const SceneParams& params :
         {SceneParams{}, SceneParams{{name == "notch" ? "scale" : "clearance", name == "notch" ? 0.80 : 0.01}}}) {
      const GeneratedScene s = generate(name, params);
      const auto backend = exact(s);
      for (const auto& passage : s.passages)
        for (const auto& shift : passage.blocked_shifts) {
          Pose moved = passage.pose;
          moved.translation += 0.99 * passage.clearance * shift.normalized();
          EXPECT_FALSE(backend->in_collision(moved)) << name << ": " << passage.description << ", shift "
                                                     << (0.99 * passage.clearance * shift.normalized()).transpose();
        }
    }
  }
}

// The brief's example, spelled out: at scale 0.95 moving the plate sideways
// by 0.05 x the corridor width (1) from inside the corridor collides, while
// half of that does not.
TEST(Scenes, NotchCorridorAdmitsHalfOfFivePercentButNotFivePercent) {
  const GeneratedScene s = generate("notch", {{"scale", 0.95}});
  const auto backend = exact(s);
  const Pose inside = s.passages.front().pose;
  for (double dx : {0.05, -0.05}) {
    Pose moved = inside;
    moved.translation.x() += dx;
    EXPECT_TRUE(backend->in_collision(moved)) << dx;
    moved.translation.x() = inside.translation.x() + dx / 2 * 0.99;
    EXPECT_FALSE(backend->in_collision(moved)) << dx / 2;
  }
}

TEST(Scenes, NotchGapsAreFalsePassages) {
  for (double scale : {0.85, 0.9, 0.95}) {
    const GeneratedScene s = generate("notch", {{"scale", scale}});
    ASSERT_EQ(s.blocked_poses.size(), 2u);
    const auto backend = exact(s);
    for (const auto& [why, pose] : s.blocked_poses) EXPECT_TRUE(backend->in_collision(pose)) << scale << ": " << why;
  }
}

// The problems are not solved by the straight motion from start to goal.
TEST(Scenes, StraightMotionFromStartToGoalCollides) {
  for (const auto& name : kScenes) {
    const GeneratedScene s = generate(name);
    const auto backend = exact(s);
    int hits = 0;
    for (int k = 0; k <= 200; ++k) hits += backend->in_collision(interpolate(s.start, s.goal, k / 200.0)) ? 1 : 0;
    EXPECT_GT(hits, 0) << name;
  }
}

TEST(Scenes, GenerationIsDeterministic) {
  for (const auto& name : kScenes) {
    const GeneratedScene a = generate(name), b = generate(name);
    EXPECT_EQ(a.robot.vertices, b.robot.vertices) << name;
    EXPECT_EQ(a.robot.triangles, b.robot.triangles) << name;
    ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
    for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
      EXPECT_EQ(a.obstacles[i].vertices, b.obstacles[i].vertices) << name;
      EXPECT_EQ(a.obstacles[i].triangles, b.obstacles[i].triangles) << name;
    }
  }
  TempDir dir;
  for (const auto& name : kScenes) {
    const auto f1 = rrrt::datasets::write_scene(generate(name), (dir.path() / "one").string());
    const auto f2 = rrrt::datasets::write_scene(generate(name), (dir.path() / "two").string());
    for (const auto& [p, q] : {std::make_pair(f1.problem, f2.problem), std::make_pair(f1.robot, f2.robot),
                               std::make_pair(f1.world, f2.world), std::make_pair(f1.witness, f2.witness)}) {
      const std::string text = read_file(p);
      EXPECT_FALSE(text.empty()) << p;
      EXPECT_EQ(text, read_file(q)) << p;
    }
  }
}

// What write_scene writes reads back as the same scene: the problem through
// read_problem / load_scene, the witness through read_path, to the bit.
TEST(Scenes, FilesReadBackAsTheGeneratedScene) {
  TempDir dir;
  for (const auto& name : kScenes) {
    const GeneratedScene s = generate(name);
    const auto files = rrrt::datasets::write_scene(s, dir.path().string());
    EXPECT_EQ(fs::path(files.problem).filename(), name + ".cfg");
    EXPECT_EQ(fs::path(files.witness).filename(), name + "-witness.path");
    const auto problem = rrrt::datasets::read_problem(files.problem);
    EXPECT_EQ(problem.robot_origin, "mean") << name;  // OMPL.app's rule, the one OMPL.app applies
    EXPECT_EQ(problem.sections.at("rrrt").at("generator"), name);
    EXPECT_LT((problem.start.translation - s.start.translation).norm(), 1e-12) << name;
    EXPECT_LT(problem.start.rotation.angularDistance(s.start.rotation), 1e-12) << name;
    EXPECT_LT((problem.goal.translation - s.goal.translation).norm(), 1e-12) << name;
    EXPECT_LT(problem.goal.rotation.angularDistance(s.goal.rotation), 1e-12) << name;
    EXPECT_EQ(problem.bounds.min, s.bounds.min) << name;
    EXPECT_EQ(problem.bounds.max, s.bounds.max) << name;
    // The robot is written centred on its OMPL.app origin: loading shifts
    // it by the float rounding left in that mean only.
    rrrt::datasets::SceneLoadInfo info;
    const auto loaded = rrrt::datasets::load_scene(problem, &info);
    double size = 0;
    for (const auto& v : s.robot.vertices) size = std::max(size, v.norm());
    EXPECT_LE(info.robot_origin.norm(), 1e-5 * size) << name << ": " << info.robot_origin.transpose();
    ASSERT_EQ(loaded.robot.vertices.size(), s.robot.vertices.size()) << name;
    for (std::size_t v = 0; v < s.robot.vertices.size(); ++v)
      EXPECT_LE((loaded.robot.vertices[v] + info.robot_origin - s.robot.vertices[v]).norm(), 1e-15 * size)
          << name << " vertex " << v;
    EXPECT_EQ(loaded.robot.triangles, s.robot.triangles) << name;
    ASSERT_EQ(loaded.obstacles.size(), 1u) << name;  // one world file: the soup union
    EXPECT_EQ(loaded.obstacles[0].num_triangles(), s.obstacle_triangles()) << name;
    const auto witness = rrrt::datasets::read_path(files.witness);
    ASSERT_EQ(witness.size(), s.witness.size()) << name;
    for (std::size_t i = 0; i < witness.size(); ++i) {
      EXPECT_EQ(witness[i].translation, s.witness[i].translation) << name;
      EXPECT_LT(witness[i].rotation.angularDistance(s.witness[i].rotation), 1e-15) << name;
    }
    // No staging leftovers.
    for (const auto& entry : fs::directory_iterator(dir.path()))
      EXPECT_EQ(entry.path().filename().string().find(".rrrt-stage"), std::string::npos) << entry.path();
  }
}

// The build generates the default scenes into RRRT_SCENES_DIR; they are the
// generator's defaults, byte for byte.
TEST(Scenes, BuildGeneratedTheDefaultScenes) {
  TempDir dir;
  for (const auto& name : kScenes) {
    const fs::path built = fs::path(RRRT_SCENES_DIR) / name;
    ASSERT_TRUE(fs::exists(built / (name + ".cfg"))) << built;
    const auto files = rrrt::datasets::write_scene(generate(name), (dir.path() / name).string());
    EXPECT_EQ(read_file(built / (name + ".cfg")), read_file(files.problem)) << name;
    EXPECT_EQ(read_file(built / (name + "_env.obj")), read_file(files.world)) << name;
    EXPECT_EQ(read_file(built / (name + "-witness.path")), read_file(files.witness)) << name;
  }
}

namespace {

void expect_input_error(const std::function<void()>& f, const std::string& pattern) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError matching " << pattern;
  } catch (const rrrt::InputError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what();
  }
}

}  // namespace

TEST(Scenes, RejectsUnknownScenesAndParametersOutOfRange) {
  expect_input_error([] { rrrt::datasets::scene_generator("bugtrap"); },
                     "unknown scene 'bugtrap' \\(expected one of: notch, torus, flange, alpha\\)");
  expect_input_error(
      [] {
        generate("notch", {{"scale", 0.79}});
      },
      "scene 'notch': --scale 0.79 is out of range \\(expected 0.8 to 0.95\\)");
  expect_input_error([] { generate("notch", {{"scale", 0.96}}); }, "--scale 0.96 is out of range");
  expect_input_error([] { generate("notch", {{"scale", std::nan("")}}); }, "--scale nan is out of range");
  expect_input_error(
      [] {
        generate("alpha", {{"clearance", 0}});
      },
      "--clearance 0 is out of range \\(expected 0.01 to 0.3\\)");
  expect_input_error([] { generate("flange", {{"clearance", 1}}); }, "--clearance 1 is out of range");
  expect_input_error(
      [] {
        generate("torus", {{"scale", 0.9}});
      },
      "scene 'torus' has no parameter --scale \\(expected --clearance\\)");
  expect_input_error([] { generate("notch", {{"clearance", 0.1}}); }, "scene 'notch' has no parameter --clearance");
}

TEST(Scenes, UnwritableOutputFolderLeavesNothingBehind) {
  TempDir dir;
  const GeneratedScene s = generate("notch");
  // A folder that cannot be created: below a regular file.
  const fs::path file = dir.path() / "plain.txt";
  std::ofstream(file) << "x";
  expect_input_error([&] { rrrt::datasets::write_scene(s, (file / "out").string()); }, "cannot create output folder");
  expect_input_error([&] { rrrt::datasets::write_scene(s, file.string()); }, "exists and is not a folder");
  // /proc refuses new entries even to root.
  expect_input_error([&] { rrrt::datasets::write_scene(s, "/proc/rrrt_scenes_test/out"); },
                     "cannot create output folder");
  EXPECT_FALSE(fs::exists("/proc/rrrt_scenes_test"));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += e.path() == file ? 0 : 1;
  EXPECT_EQ(entries, 0u);
}

// The builders on their own: small hand-checked cases.
TEST(MeshBuilders, ExtrudedPolygonHasFourNMinusFourTriangles) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto cube = rrrt::datasets::extrude_polygon(square, 0, 1, "cube");
  EXPECT_EQ(cube.num_triangles(), 12u);
  EXPECT_NEAR(rrrt::datasets::check_mesh(cube).signed_volume, 1.0, 1e-15);
  // Clockwise input is accepted and comes out outward too.
  const std::vector<Eigen::Vector2d> cw(square.rbegin(), square.rend());
  EXPECT_NEAR(rrrt::datasets::check_mesh(rrrt::datasets::extrude_polygon(cw, 0, 2, "c")).signed_volume, 2.0, 1e-15);
  // A non-convex U (8 vertices): 28 triangles, area 3 x 3 - 1 x 2 = 7.
  const std::vector<Eigen::Vector2d> u = {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  const auto prism = rrrt::datasets::extrude_polygon(u, 0, 1, "u");
  EXPECT_EQ(prism.num_triangles(), 28u);
  EXPECT_NEAR(rrrt::datasets::check_mesh(prism).signed_volume, 7.0, 1e-12);
  EXPECT_TRUE(rrrt::datasets::check_mesh(prism).closed_oriented);
}

TEST(MeshBuilders, CellSolidTorusAndTubeVolumes) {
  using rrrt::datasets::check_mesh;
  // A 2 x 1 x 1 slab of two cells: shared face dropped, 2 x 5 faces kept.
  const auto slab = rrrt::datasets::cell_solid(
      {0, 1, 2}, {0, 1}, {0, 1}, [](int, int, int) { return true; }, "slab");
  EXPECT_EQ(slab.num_triangles(), 20u);
  EXPECT_NEAR(check_mesh(slab).signed_volume, 2.0, 1e-15);
  const double pi = std::acos(-1.0);
  // An inscribed torus is slightly smaller than 2 pi^2 R r^2.
  const auto t = rrrt::datasets::torus(3, 1, 72, 20, Pose(), "t");
  EXPECT_EQ(t.num_triangles(), 2880u);
  const double smooth = 2 * pi * pi * 3;
  EXPECT_LT(check_mesh(t).signed_volume, smooth);
  EXPECT_GT(check_mesh(t).signed_volume, 0.97 * smooth);
  // A straight solid tube is an exact prism: 12-gon area x length.
  const auto tube = rrrt::datasets::tube({{0, 0, 0}, {0, 0, 1}, {0, 0, 3}}, 1, 12, {1, 0, 0}, "tube");
  EXPECT_EQ(tube.num_triangles(), 2u * 12 * 2 + 2 * 10);
  EXPECT_NEAR(check_mesh(tube).signed_volume, 3 * 6 * std::sin(pi / 6) * 1, 1e-12);
  // A pipe: annulus x length, 4 n (m + 1) triangles.
  const auto pipe = rrrt::datasets::tube({{0, 0, 0}, {0, 0, 2}}, 1, 12, {1, 0, 0}, "pipe", 0.5);
  EXPECT_EQ(pipe.num_triangles(), 4u * 12 * 2);
  EXPECT_NEAR(check_mesh(pipe).signed_volume, 2 * 6 * std::sin(pi / 6) * (1 - 0.25), 1e-12);
  EXPECT_TRUE(check_mesh(pipe).closed_oriented);
}

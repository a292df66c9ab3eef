// Collision query micro-benchmark: the exact backend ("cgal") against FCL
// (OBBRSS) and CGAL's stock Rigid_triangle_mesh_collision_detection, on the
// same random poses (uniform positions in the problem's volume, uniform
// rotations, seed 1): alpha-1.5 and cubicles from ../shared, and a generated
// scene (two tori) that needs no data. "<problem>-path" instead uses 2000
// poses along OMPL.app's shipped solution path (narrow passages: mostly
// free, close to contact).
//
//   build/tests/rrrt_microbench --benchmark_filter=Collision
//   build/tests/rrrt_microbench --benchmark_filter=BM_CollisionBatch   (see below)
//
// BM_CollisionRatio/<problem> times both backends over the same pose list in
// one run (thread CPU time) and reports cgal_us and fcl_us per query and
// their ratio (cgal / fcl), the fraction of poses in collision for each,
// and the number of poses (of 2000) on which they disagree.
#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/cgal/stock_cgal_collision.h"
#include "geometry/collision_backend.h"
#include "planning/space/se3_space.h"
#include "support/test_meshes.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>

namespace {

using namespace rrrt::geometry;

struct BenchProblem {
  Scene scene;
  std::vector<Pose> poses;
  std::map<std::string, std::unique_ptr<CollisionBackend>> backends;
  std::unique_ptr<rrrt::geometry::cgal::StockCgalCollision> stock;
  std::string error;
};

constexpr int kPoses = 2000;

std::vector<Pose> random_poses(const Bounds3& bounds, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Pose> poses;
  for (int i = 0; i < kPoses; ++i) {
    Pose p = rrrt::test::random_pose(rng, 0, 1);
    p.translation = bounds.min + p.translation.cwiseProduct(bounds.extent());
    poses.push_back(p);
  }
  return poses;
}

// Scene as OMPL.app sets it up (datasets::load_scene).
void load_problem(BenchProblem& out, const std::string& cfg) {
  if (!std::filesystem::exists(cfg)) {
    out.error = "shared data not found: " + cfg;
    return;
  }
  const rrrt::datasets::Problem problem = rrrt::datasets::read_problem(cfg);
  out.scene = rrrt::datasets::load_scene(problem);
  out.poses = random_poses(problem.bounds, 1);
}

// Poses along OMPL.app's shipped solution path (piecewise lerp + slerp):
// a narrow-passage workload, mostly free and close to contact.
void load_path_problem(BenchProblem& out, const std::string& base) {
  const std::string cfg = base + ".cfg", path_file = base + ".path";
  if (!std::filesystem::exists(cfg) || !std::filesystem::exists(path_file)) {
    out.error = "shared data not found: " + path_file;
    return;
  }
  out.scene = rrrt::datasets::load_scene(rrrt::datasets::read_problem(cfg));
  const std::vector<Pose> way = rrrt::datasets::read_path(path_file);
  for (int i = 0; i < kPoses; ++i) {
    const double s = static_cast<double>(i) * static_cast<double>(way.size() - 1) / kPoses;
    const auto k = static_cast<std::size_t>(s);
    const double f = s - static_cast<double>(k);
    const Pose& a = way[k];
    const Pose& b = way[std::min(k + 1, way.size() - 1)];
    out.poses.emplace_back((1 - f) * a.translation + f * b.translation, a.rotation.slerp(f, b.rotation));
  }
}

BenchProblem& problem(const std::string& name) {
  static std::map<std::string, BenchProblem> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  BenchProblem& p = cache[name];
  try {
    if (name == "tori") {
      p.scene.robot = rrrt::test::torus_mesh(0.6, 0.15, 48, 24);
      p.scene.obstacles.push_back(rrrt::test::torus_mesh(1.0, 0.3, 64, 32));
      Bounds3 b;
      b.min = Eigen::Vector3d::Constant(-1.5);
      b.max = Eigen::Vector3d::Constant(1.5);
      p.poses = random_poses(b, 1);
    } else if (name.size() > 5 && name.compare(name.size() - 5, 5, "-path") == 0) {
      load_path_problem(p, std::string(RRRT_OMPLAPP_DIR) + "/" + name.substr(0, name.size() - 5));
    } else {
      load_problem(p, std::string(RRRT_OMPLAPP_DIR) + "/" + name + ".cfg");
    }
  } catch (const std::exception& e) {
    p.error = e.what();
  }
  return p;
}

CollisionBackend* backend(BenchProblem& p, const std::string& name) {
  auto& b = p.backends[name];
  if (!b) b = make_collision_backend(name, p.scene);
  return b.get();
}

void BM_Collision(benchmark::State& state, const std::string& name, const std::string& which) {
  BenchProblem& p = problem(name);
  if (!p.error.empty()) {
    state.SkipWithError(p.error.c_str());
    return;
  }
  CollisionBackend* b = backend(p, which);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const bool hit = b->in_collision(p.poses[i++ % p.poses.size()]);
    hits += hit;
    benchmark::DoNotOptimize(hit);
  }
  state.counters["collide_frac"] = static_cast<double>(hits) / static_cast<double>(i);
  state.counters["robot_tris"] = static_cast<double>(p.scene.robot.num_triangles());
  state.counters["obstacle_tris"] = static_cast<double>(p.scene.obstacles[0].num_triangles());
}

void BM_CollisionStockCgal(benchmark::State& state, const std::string& name) {
  BenchProblem& p = problem(name);
  if (!p.error.empty()) {
    state.SkipWithError(p.error.c_str());
    return;
  }
  try {
    if (!p.stock) p.stock = std::make_unique<rrrt::geometry::cgal::StockCgalCollision>(p.scene, /*repair=*/true);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const bool hit = p.stock->collides(p.poses[i++ % p.poses.size()]);
    hits += hit;
    benchmark::DoNotOptimize(hit);
  }
  state.counters["collide_frac"] = static_cast<double>(hits) / static_cast<double>(i);
}

// CPU time of this thread (immune to other processes on a loaded machine).
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Both backends over the whole pose list per iteration, each timed as one
// batch in thread CPU time, alternating which goes first: the ratio is from
// one run on the same poses.
void BM_CollisionRatio(benchmark::State& state, const std::string& name) {
  BenchProblem& p = problem(name);
  if (!p.error.empty()) {
    state.SkipWithError(p.error.c_str());
    return;
  }
  CollisionBackend* exact = backend(p, "cgal");
  CollisionBackend* fcl = backend(p, "fcl");
  const std::size_t n = p.poses.size();
  std::vector<char> e(n), f(n);
  auto batch = [&](CollisionBackend* b, std::vector<char>& out) {
    const double t0 = thread_seconds();
    for (std::size_t i = 0; i < n; ++i) out[i] = b->in_collision(p.poses[i]);
    return thread_seconds() - t0;
  };
  double exact_s = 0, fcl_s = 0;
  bool exact_first = true;
  for (auto _ : state) {
    if (exact_first) {
      exact_s += batch(exact, e);
      fcl_s += batch(fcl, f);
    } else {
      fcl_s += batch(fcl, f);
      exact_s += batch(exact, e);
    }
    exact_first = !exact_first;
  }
  std::size_t exact_hits = 0, fcl_hits = 0, disagree = 0;
  for (std::size_t i = 0; i < n; ++i) {
    exact_hits += e[i] != 0;
    fcl_hits += f[i] != 0;
    disagree += (e[i] != 0) != (f[i] != 0);
  }
  const double queries = static_cast<double>(n) * static_cast<double>(state.iterations());
  state.counters["cgal_us"] = 1e6 * exact_s / queries;
  state.counters["fcl_us"] = 1e6 * fcl_s / queries;
  state.counters["ratio"] = exact_s / fcl_s;
  state.counters["cgal_collide_frac"] = static_cast<double>(exact_hits) / static_cast<double>(n);
  state.counters["fcl_collide_frac"] = static_cast<double>(fcl_hits) / static_cast<double>(n);
  state.counters["disagree"] = static_cast<double>(disagree);
}

// The C++ side of the Python batch-query comparison: the exact backend's
// collision query over the pose set rrrt.random_poses(problem, 2000, seed=1)
// returns in Python (planning::sample_uniform_poses), one plain loop of
// CollisionBackend::in_collision per iteration, thread CPU time.
// tests/bench/python_batch_ratio.py runs this and the Python batch call
// (Backend.collide on an (N, 7) array) on the same poses in one run and
// reports the ratio. Counters: us (per query), hits (poses in collision).
constexpr std::size_t kBatchPoses = 2000;
constexpr std::uint64_t kBatchSeed = 1;

struct BatchProblem {
  std::unique_ptr<CollisionBackend> backend;
  std::vector<Pose> poses;
  std::string error;
};

std::string batch_cfg(const std::string& name) {
  if (name == "notch") return std::string(RRRT_SCENES_DIR) + "/notch/notch.cfg";
  return std::string(RRRT_OMPLAPP_DIR) + "/" + name + ".cfg";
}

BatchProblem& batch_problem(const std::string& name) {
  static std::map<std::string, BatchProblem> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  BatchProblem& p = cache[name];
  const std::string cfg = batch_cfg(name);
  if (!std::filesystem::exists(cfg)) {
    p.error = "not found: " + cfg;
    return p;
  }
  try {
    const rrrt::datasets::Problem problem = rrrt::datasets::read_problem(cfg);
    p.backend = make_collision_backend("cgal", rrrt::datasets::load_scene(problem));
    p.poses = rrrt::planning::sample_uniform_poses(problem.bounds, kBatchPoses, kBatchSeed);
  } catch (const std::exception& e) {
    p.error = e.what();
  }
  return p;
}

void BM_CollisionBatch(benchmark::State& state, const std::string& name) {
  BatchProblem& p = batch_problem(name);
  if (!p.error.empty()) {
    state.SkipWithError(p.error.c_str());
    return;
  }
  std::vector<char> hit(p.poses.size());
  double seconds = 0;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    for (std::size_t i = 0; i < p.poses.size(); ++i) hit[i] = p.backend->in_collision(p.poses[i]);
    seconds += thread_seconds() - t0;
    benchmark::DoNotOptimize(hit.data());
  }
  std::size_t hits = 0;
  for (char h : hit) hits += h != 0;
  state.counters["us"] =
      1e6 * seconds / (static_cast<double>(p.poses.size()) * static_cast<double>(state.iterations()));
  state.counters["hits"] = static_cast<double>(hits);
}

const bool registered = [] {
  for (const std::string name : {"alpha-1.5", "cubicles", "tori", "alpha-1.5-path", "cubicles-path"}) {
    for (const std::string which : {"cgal", "fcl"})
      benchmark::RegisterBenchmark(("BM_Collision/" + name + "/" + which).c_str(), BM_Collision, name, which);
    benchmark::RegisterBenchmark(("BM_CollisionStockCgal/" + name).c_str(), BM_CollisionStockCgal, name);
    benchmark::RegisterBenchmark(("BM_CollisionRatio/" + name).c_str(), BM_CollisionRatio, name)
        ->Unit(benchmark::kMillisecond);
  }
  for (const std::string name : {"notch", "alpha-1.5", "cubicles"})
    benchmark::RegisterBenchmark(("BM_CollisionBatch/" + name).c_str(), BM_CollisionBatch, name)
        ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

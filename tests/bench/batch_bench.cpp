// The C++ side of the Python batch-query comparison: the exact backend's
// collision query over the pose set the Python module's
// rrrt.random_poses(problem, 2000, seed=1) returns (planning::
// sample_uniform_poses), one plain loop of CollisionBackend::in_collision
// per iteration, timed in thread CPU time. tests/bench/python_batch_ratio.py
// runs this and the Python batch call on the same poses in one run and
// reports the ratio.
//
//   build/tests/rrrt_microbench --benchmark_filter=BM_CollisionBatch
//
// Counters: us (per query), hits (poses in collision, of 2000).
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "planning/se3_space.h"

#include <benchmark/benchmark.h>

#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace rrrt;

constexpr std::size_t kBatchPoses = 2000;
constexpr std::uint64_t kBatchSeed = 1;

struct BatchProblem {
  std::unique_ptr<geometry::CollisionBackend> backend;
  std::vector<geometry::Pose> poses;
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
    const datasets::Problem problem = datasets::read_problem(cfg);
    p.backend = geometry::make_collision_backend("cgal", datasets::load_scene(problem));
    p.poses = planning::sample_uniform_poses(problem.bounds, kBatchPoses, kBatchSeed);
  } catch (const std::exception& e) {
    p.error = e.what();
  }
  return p;
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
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
    const double t0 = thread_cpu_seconds();
    for (std::size_t i = 0; i < p.poses.size(); ++i) hit[i] = p.backend->in_collision(p.poses[i]);
    seconds += thread_cpu_seconds() - t0;
    benchmark::DoNotOptimize(hit.data());
  }
  std::size_t hits = 0;
  for (char h : hit) hits += h != 0;
  state.counters["us"] = 1e6 * seconds / (static_cast<double>(p.poses.size()) * static_cast<double>(state.iterations()));
  state.counters["hits"] = static_cast<double>(hits);
}

const bool registered = [] {
  for (const std::string name : {"notch", "alpha-1.5", "cubicles"})
    benchmark::RegisterBenchmark(("BM_CollisionBatch/" + name).c_str(), BM_CollisionBatch, name)
        ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

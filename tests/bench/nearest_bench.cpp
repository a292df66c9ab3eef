// Nearest-neighbour queries under DISP: the embedding kd-tree against brute
// force, at 1k, 10k and 100k stored poses. Run:
//   ./build/tests/rrrt_microbench --benchmark_filter=Nearest
// BM_NearestSpeedup times both structures on the same queries in the same
// run and reports speedup = brute time / kd-tree time.
#include "planning/nearest/brute_force_nearest.h"
#include "planning/nearest/disp_kd_tree.h"
#include "planning/space/random.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>

namespace {

using namespace rrrt::planning;
using rrrt::geometry::DispMetric;
using rrrt::geometry::Pose;
using V = Eigen::Vector3d;

// A robot of 1.5 x 0.6 x 0.3 with 120 hull vertices (points on an
// ellipsoid), in a 20^3 box: poses spread like a planner's samples.
std::shared_ptr<const DispMetric> robot() {
  static const auto metric = [] {
    Rng rng(1);
    std::vector<V> pts;
    for (int i = 0; i < 120; ++i) {
      const V u = V(rng.normal(), rng.normal(), rng.normal()).normalized();
      pts.emplace_back(1.5 * u.x(), 0.6 * u.y(), 0.3 * u.z());
    }
    return std::make_shared<const DispMetric>(DispMetric::from_points(pts));
  }();
  return metric;
}

Pose sample(Rng& rng) {
  return Pose(V(rng.uniform(0, 20), rng.uniform(0, 20), rng.uniform(0, 20)), rng.uniform_rotation());
}

template <class Structure>
std::unique_ptr<Structure> filled(std::size_t n) {
  auto s = std::make_unique<Structure>(robot());
  Rng rng(7);
  for (std::size_t i = 0; i < n; ++i) s->add(sample(rng));
  return s;
}

template <class Structure>
void BM_Nearest(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto s = filled<Structure>(n);
  Rng rng(99);
  s->reset_counters();
  for (auto _ : state) benchmark::DoNotOptimize(s->nearest(sample(rng)));
  state.counters["exact_disp_per_query"] = benchmark::Counter(static_cast<double>(s->counters().exact_distances) /
                                                              static_cast<double>(s->counters().queries));
}
BENCHMARK_TEMPLATE(BM_Nearest, DispKdTree)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_Nearest, BruteForceNearest)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

template <class Structure>
void BM_KNearest10(benchmark::State& state) {
  const auto s = filled<Structure>(static_cast<std::size_t>(state.range(0)));
  Rng rng(98);
  for (auto _ : state) benchmark::DoNotOptimize(s->k_nearest(sample(rng), 10));
}
BENCHMARK_TEMPLATE(BM_KNearest10, DispKdTree)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// Both structures on the same queries, timed here: the ratio is the figure.
void BM_NearestSpeedup(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto tree = filled<DispKdTree>(n);
  const auto brute = filled<BruteForceNearest>(n);
  using Clock = std::chrono::steady_clock;
  double t_tree = 0, t_brute = 0;
  std::size_t mismatches = 0;
  Rng rng(97);
  for (auto _ : state) {
    const Pose q = sample(rng);
    const auto t0 = Clock::now();
    const Neighbor a = tree->nearest(q);
    const auto t1 = Clock::now();
    const Neighbor b = brute->nearest(q);
    const auto t2 = Clock::now();
    t_tree += std::chrono::duration<double>(t1 - t0).count();
    t_brute += std::chrono::duration<double>(t2 - t1).count();
    mismatches += !(a == b);
  }
  state.counters["tree_us"] = 1e6 * t_tree / static_cast<double>(state.iterations());
  state.counters["brute_us"] = 1e6 * t_brute / static_cast<double>(state.iterations());
  state.counters["speedup"] = t_brute / t_tree;
  state.counters["mismatches"] = static_cast<double>(mismatches);
}
BENCHMARK(BM_NearestSpeedup)->Arg(1000)->Arg(10000)->Arg(100000)->Iterations(200)->Unit(benchmark::kMillisecond);

}  // namespace

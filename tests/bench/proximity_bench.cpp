// Distance and contact query micro-benchmark: the exact backend ("cgal")
// against FCL (OBBRSS) on the same poses, on alpha-1.5 from ../shared.
//
//   build/tests/rrrt_microbench --benchmark_filter=Proximity
//
// Pose sets (seed 1): "uniform" (positions uniform in the problem's volume,
// uniform rotations), "near" (bisected onto the contact space between a
// random free and a random colliding pose, free side: where the retraction
// queries) and "path" (along OMPL.app's shipped solution path: narrow
// passage, mostly free).
//
// BM_ProximityDistanceRatio/<set> and BM_ProximityCollisionRatio/<set> time
// both backends over the same pose list in one run (thread CPU time,
// alternating which goes first) and report cgal_us and fcl_us per query and
// their ratio (cgal / fcl); the distance benchmark also reports the largest
// difference between the two distances (max_abs_diff, scene units).
// BM_ProximityClearanceRatio/<set> times the exact certification query
// (clearance at 1% of the bounds' largest extent) against FCL's collision
// query on the same poses. BM_ProximityContacts/<set> times the exact contact query (eps = 1e-3 of the
// volume's diagonal), which FCL does not have, and reports the mean number
// of certified pairs.
#include "datasets/path_file.h"
#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "support/test_meshes.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>

namespace {

using namespace rrrt::geometry;

constexpr int kPoses = 500;

struct ProximityProblem {
  Scene scene;
  Bounds3 bounds;
  std::map<std::string, std::vector<Pose>> poses;
  std::unique_ptr<CollisionBackend> exact, fcl;
  std::string error;
};

Pose lerp(const Pose& a, const Pose& b, double s) {
  return Pose((1 - s) * a.translation + s * b.translation, a.rotation.slerp(s, b.rotation).normalized());
}

ProximityProblem& alpha() {
  static ProximityProblem p = [] {
    ProximityProblem out;
    const std::string base = std::string(RRRT_OMPLAPP_DIR) + "/alpha-1.5";
    if (!std::filesystem::exists(base + ".cfg") || !std::filesystem::exists(base + ".path")) {
      out.error = "shared data not found: " + base + ".cfg";
      return out;
    }
    try {
      const auto problem = rrrt::datasets::read_problem(base + ".cfg");
      out.scene = rrrt::datasets::load_scene(problem);
      out.bounds = problem.bounds;
      out.exact = make_collision_backend("cgal", out.scene);
      out.fcl = make_collision_backend("fcl", out.scene);
      std::mt19937 rng(1);
      auto random = [&] {
        Pose q = rrrt::test::random_pose(rng, 0, 1);
        q.translation = out.bounds.min + q.translation.cwiseProduct(out.bounds.extent());
        return q;
      };
      auto& uniform = out.poses["uniform"];
      for (int i = 0; i < kPoses; ++i) uniform.push_back(random());
      auto& near = out.poses["near"];
      while (static_cast<int>(near.size()) < kPoses) {
        Pose a = random(), b = random();
        const bool ca = out.exact->in_collision(a), cb = out.exact->in_collision(b);
        if (ca == cb) continue;
        if (ca) std::swap(a, b);
        double lo = 0, hi = 1;
        for (int k = 0; k < 40; ++k) {
          const double mid = 0.5 * (lo + hi);
          (out.exact->in_collision(lerp(a, b, mid)) ? hi : lo) = mid;
        }
        near.push_back(lerp(a, b, lo));
      }
      const auto way = rrrt::datasets::read_path(base + ".path");
      auto& path = out.poses["path"];
      for (int i = 0; i < kPoses; ++i) {
        const double s = static_cast<double>(i) * static_cast<double>(way.size() - 1) / kPoses;
        const auto k = static_cast<std::size_t>(s);
        path.push_back(lerp(way[k], way[std::min(k + 1, way.size() - 1)], s - static_cast<double>(k)));
      }
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    return out;
  }();
  return p;
}

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Times `exact_query` on the exact backend against `fcl_query` on FCL.
template <class ExactQuery, class FclQuery>
void ratio_benchmark(benchmark::State& state, const std::string& set, ExactQuery&& exact_query, FclQuery&& fcl_query,
                     bool distance) {
  ProximityProblem& p = alpha();
  if (!p.error.empty()) {
    state.SkipWithError(p.error.c_str());
    return;
  }
  const auto& poses = p.poses[set];
  std::vector<double> e(poses.size()), f(poses.size());
  auto batch = [&](const CollisionBackend& b, auto&& query, std::vector<double>& out) {
    const double t0 = thread_seconds();
    for (std::size_t i = 0; i < poses.size(); ++i) out[i] = query(b, poses[i]);
    return thread_seconds() - t0;
  };
  double exact_s = 0, fcl_s = 0;
  bool exact_first = true;
  for (auto _ : state) {
    if (exact_first) {
      exact_s += batch(*p.exact, exact_query, e);
      fcl_s += batch(*p.fcl, fcl_query, f);
    } else {
      fcl_s += batch(*p.fcl, fcl_query, f);
      exact_s += batch(*p.exact, exact_query, e);
    }
    exact_first = !exact_first;
  }
  const double queries = static_cast<double>(poses.size()) * static_cast<double>(state.iterations());
  state.counters["cgal_us"] = 1e6 * exact_s / queries;
  state.counters["fcl_us"] = 1e6 * fcl_s / queries;
  state.counters["ratio"] = exact_s / fcl_s;
  if (distance) {
    double diff = 0;
    for (std::size_t i = 0; i < poses.size(); ++i) diff = std::max(diff, std::abs(e[i] - f[i]));
    state.counters["max_abs_diff"] = diff;
  }
}

double distance_query(const CollisionBackend& b, const Pose& pose) {
  DistanceResult r;
  b.distance(pose, DistanceRequest{}, r);
  return r.distance;
}

double collision_query(const CollisionBackend& b, const Pose& pose) { return b.in_collision(pose) ? 1.0 : 0.0; }

void BM_ProximityDistanceRatio(benchmark::State& state, const std::string& set) {
  ratio_benchmark(state, set, distance_query, distance_query, true);
}

void BM_ProximityCollisionRatio(benchmark::State& state, const std::string& set) {
  ratio_benchmark(state, set, collision_query, collision_query, false);
}

// The certification query (clearance at 1% of the bounds' largest extent,
// the default motion resolution) against FCL's collision query.
void BM_ProximityClearanceRatio(benchmark::State& state, const std::string& set) {
  const double tolerance = 0.01 * alpha().bounds.extent().maxCoeff();
  ratio_benchmark(
      state, set,
      [tolerance](const CollisionBackend& b, const Pose& pose) {
        ClearanceRequest request;
        request.translation = tolerance;
        ClearanceResult r;
        b.clearance(pose, request, r);
        return r.clear ? 1.0 : 0.0;
      },
      collision_query, false);
}

void BM_ProximityContacts(benchmark::State& state, const std::string& set) {
  ProximityProblem& p = alpha();
  if (!p.error.empty()) {
    state.SkipWithError(p.error.c_str());
    return;
  }
  const auto& poses = p.poses[set];
  ContactRequest req;
  req.eps = 1e-3 * p.bounds.extent().norm();
  std::size_t i = 0, pairs = 0;
  for (auto _ : state) {
    ContactResult r;
    p.exact->contacts(poses[i++ % poses.size()], req, r);
    pairs += r.pairs.size();
    benchmark::DoNotOptimize(r.pairs.data());
  }
  state.counters["pairs"] = static_cast<double>(pairs) / static_cast<double>(i);
  state.counters["eps"] = req.eps;
}

const bool registered = [] {
  for (const std::string set : {"uniform", "near", "path"}) {
    benchmark::RegisterBenchmark(("BM_ProximityCollisionRatio/" + set).c_str(), BM_ProximityCollisionRatio, set)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_ProximityDistanceRatio/" + set).c_str(), BM_ProximityDistanceRatio, set)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_ProximityClearanceRatio/" + set).c_str(), BM_ProximityClearanceRatio, set)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_ProximityContacts/" + set).c_str(), BM_ProximityContacts, set)
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace

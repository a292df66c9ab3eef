// Rendering speed: a 1600x1200 figure of a flange-sized scene (~8,800
// triangles) with a 2,000-node tree, against the same image empty (the
// fixed cost of the context, clearing and downsampling) as the baseline.
//
// Set RRRT_BENCH_PNG=DIR to also write the rendered figures there.
#include "render/image.h"
#include "render/planning_figure.h"
#include "render/render_meshes.h"
#include "render/renderer.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>
#include <string>

namespace {

using namespace rrrt;
using Eigen::Vector3d;

struct FlangeLike {
  geometry::TriangleMesh robot = render::test::elbow(0.45, 1.6, 1.5707963, 40, 44);           // 3,520 triangles
  std::vector<geometry::TriangleMesh> obstacles{render::test::annulus(0.62, 3.0, 0.8, 664)};  // 5,312
  render::PlanningFigureData data;

  FlangeLike() {
    data.start = geometry::Pose(Vector3d(0, 0, 0.3), Eigen::Quaterniond::Identity());
    data.goal = geometry::Pose(Vector3d(2.5, 1.0, 4.0),
                               Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Vector3d(1, 1, 0).normalized())));
    for (int i = 0; i <= 20; ++i) {
      const double t = i / 20.0;
      data.path.emplace_back(data.start->translation + t * (data.goal->translation - data.start->translation) +
                                 Vector3d(0, 0, 0.8 * std::sin(3.14159 * t)),
                             data.start->rotation.slerp(t, data.goal->rotation));
    }
    // A seeded random tree growing from the start: 2,000 nodes.
    std::mt19937 rng(7);
    std::normal_distribution<double> step(0.0, 0.35);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    render::TreeDrawing tree;
    tree.nodes.push_back({*data.start, -1, render::kTagFreeSample, 0.0});
    for (int i = 1; i < 2000; ++i) {
      const int parent = static_cast<int>(rng() % static_cast<unsigned>(i));
      const auto& p = tree.nodes[static_cast<std::size_t>(parent)].pose;
      Eigen::Quaterniond q(unit(rng), unit(rng), unit(rng), unit(rng));
      q.normalize();
      Vector3d pos = p.translation + Vector3d(step(rng), step(rng), step(rng));
      pos = pos.cwiseMax(Vector3d(-4, -4, -2)).cwiseMin(Vector3d(4, 4, 5));
      tree.nodes.push_back({geometry::Pose(pos, q), parent, static_cast<int>(rng() % 4), 0.01 * i});
    }
    data.tree = tree;
  }
};

render::Camera big_camera() {
  render::Camera c;
  c.width = 1600;
  c.height = 1200;
  c.supersample = 3;
  c.line_scale = 1.5;
  return c;
}

void maybe_write(const render::Image& img, const char* name) {
  if (const char* dir = std::getenv("RRRT_BENCH_PNG")) render::write_png(img, std::string(dir) + "/" + name);
}

void BM_Render1600x1200_Empty(benchmark::State& state) {
  const render::RenderScene empty;
  for (auto _ : state) benchmark::DoNotOptimize(render::render(empty, big_camera()));
}

void BM_Render1600x1200_FlangeLikeScene(benchmark::State& state) {
  FlangeLike f;
  f.data.tree.reset();
  const auto scene = render::planning_figure(f.robot, f.obstacles, f.data);
  render::Image img;
  for (auto _ : state) benchmark::DoNotOptimize(img = render::render(scene, big_camera()));
  maybe_write(img, "bench_flange_path.png");
}

void BM_Render1600x1200_FlangeLikeSceneTree2000(benchmark::State& state) {
  FlangeLike f;
  render::FigureStyle style;
  style.translucent_obstacles = true;
  const auto scene = render::planning_figure(f.robot, f.obstacles, f.data, style);
  render::Image img;
  for (auto _ : state) benchmark::DoNotOptimize(img = render::render(scene, big_camera()));
  maybe_write(img, "bench_flange_tree.png");
}

void BM_FigureBuildAndRenderAndPng_Tree2000(benchmark::State& state) {
  // What `rrrt render` does after loading: build the scene, render, write.
  FlangeLike f;
  const std::string out =
      std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/rrrt_render_bench.png";
  for (auto _ : state) {
    const auto scene = render::planning_figure(f.robot, f.obstacles, f.data);
    render::write_png(render::render(scene, big_camera()), out);
  }
  std::remove(out.c_str());
}

BENCHMARK(BM_Render1600x1200_Empty)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Render1600x1200_FlangeLikeScene)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Render1600x1200_FlangeLikeSceneTree2000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FigureBuildAndRenderAndPng_Tree2000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

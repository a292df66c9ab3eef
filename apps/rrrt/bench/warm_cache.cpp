#include "rrrt/bench/warm_cache.h"

#include "datasets/problem_file.h"
#include "datasets/problem_scene.h"
#include "geometry/collision_backend.h"
#include "geometry/scene_cache.h"
#include "rrrt/progress.h"

#include <chrono>
#include <exception>
#include <set>
#include <string>

namespace rrrt::app {

double warm_scene_cache(const BenchPlan& plan, const std::vector<std::size_t>& cells, bool quiet) {
  if (!geometry::scene_cache_settings().enabled) return 0;
  const auto start = std::chrono::steady_clock::now();
  std::set<std::string> problems;
  for (std::size_t c : cells) problems.insert(plan.cells.at(c).cfg);
  ProgressLine progress("bench: warming the scene cache", quiet);
  std::size_t done = 0;
  for (const auto& cfg : problems) {
    progress.update(done++, problems.size());
    try {
      const datasets::Problem problem = datasets::read_problem(cfg);
      const geometry::Scene scene = datasets::load_scene(problem);
      // Certification is always exact: every run builds the exact backend.
      geometry::make_collision_backend("cgal", scene);
    } catch (const std::exception&) {
      // A problem that does not load is left to its runs, whose rows say why.
    }
  }
  progress.finish();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace rrrt::app

#pragma once
// Warming the scene cache before a sweep: every problem's scene is loaded
// and its exact backend built once, so that the runs (each its own
// process) map them instead of building them.
#include "rrrt/bench/plan.h"

#include <cstddef>
#include <vector>

namespace rrrt::app {

/// Loads the scene of every problem among `cells` once (nothing when the
/// scene cache is off). Returns the seconds it took.
double warm_scene_cache(const BenchPlan& plan, const std::vector<std::size_t>& cells, bool quiet);

}  // namespace rrrt::app

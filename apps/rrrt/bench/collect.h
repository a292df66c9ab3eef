#pragma once
// `rrrt bench collect`: a results folder's row files into results.csv,
// results.json, ompl/PROBLEM.log, summary.txt and the plots.
#include <cstddef>
#include <filesystem>

namespace rrrt::app {

struct CollectOptions {
  bool plots = true;
  /// Seconds the runs took as a whole (OMPL's "seconds spent to collect the
  /// data"); negative: the sum of the runs' wall times (a cluster's runs
  /// overlap in ways we cannot see from here).
  double total_seconds = -1;
};

/// Writes every output of DIR (replacing an earlier collection's) with one
/// row per grid cell in grid order. A cell without a row file is written
/// with why, never dropped: Slurm's state of its task ("cancelled", "slurm
/// timeout", "node failure", "pending"...) or "missing". Prints the summary.
/// Returns the number of cells without a result (`rrrt bench --resume DIR`
/// runs them); throws InputError when DIR holds no benchmark plan.
std::size_t collect(const std::filesystem::path& dir, const CollectOptions& options);

}  // namespace rrrt::app

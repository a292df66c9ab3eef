#pragma once
// The grid of one `rrrt bench` (problems x planners x seeds), saved in its
// results folder as bench.json, and one grid cell's run and row file.
//
// The folder alone is enough to run any cell, to collect the results and to
// resume: each cell's run writes runs/STEM.row (its results.csv row, as
// JSON; not .json, which runs/ keeps for `rrrt plan`'s statistics)
// atomically when it ends, so "a cell has a result" means "its row file
// exists", whichever engine (local threads or a Slurm array task) ran it.
#include "rrrt/bench/report.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rrrt::app {

/// One cell of the grid: one isolated `rrrt plan` run.
struct BenchCell {
  std::string cfg;      ///< problem file, absolute (tasks may start in another folder)
  std::string problem;  ///< the problem's name
  std::string planner;
  std::uint64_t seed = 0;
  double time_limit = 0;  ///< seconds, the run's own limit
};

/// What `rrrt bench` was asked to run, in the order of the results' rows.
struct BenchPlan {
  BenchSetup setup;  ///< as at submission (total_seconds is filled at collection)
  std::vector<BenchCell> cells;
  std::vector<std::string> plan_args;  ///< extra `rrrt plan` options for every run
};

/// "PROBLEM-PLANNER-SEED": the cell's file names under runs/.
std::string cell_stem(const BenchCell& cell);
std::filesystem::path row_file(const std::filesystem::path& dir, const BenchCell& cell);

/// DIR/bench.json.
std::filesystem::path plan_file(const std::filesystem::path& dir);
void write_plan(const std::filesystem::path& dir, const BenchPlan& plan);
/// Throws InputError naming the file when DIR holds no readable bench.json.
BenchPlan read_plan(const std::filesystem::path& dir);

/// The wall-clock backstop of a run (s): its own time limit normally ends it
/// first; the backstop kills hangs.
double backstop_seconds(const BenchCell& cell);

/// Runs cell `index` as an isolated `rrrt plan` child of the program `exe`
/// (outputs runs/STEM.json and .log), writes its row file and returns the row.
BenchRun run_cell(const std::string& exe, const std::filesystem::path& dir, const BenchPlan& plan, std::size_t index);

/// The cell's row when its run has ended (std::nullopt when it has no result
/// yet); throws InputError for an unreadable row file.
std::optional<BenchRun> read_row(const std::filesystem::path& dir, const BenchCell& cell);
/// Indices of the cells without a row file, in grid order.
std::vector<std::size_t> cells_without_result(const std::filesystem::path& dir, const BenchPlan& plan);

/// This machine's name.
std::string host_name();

}  // namespace rrrt::app

#pragma once
// The ways `rrrt bench` runs besides a fresh grid (commands/bench.cpp):
// the engine options, running or submitting a plan's cells, and the
// `collect`, `task` and `--resume` forms.
#include "rrrt/bench/engine.h"
#include "rrrt/bench/plan.h"
#include "rrrt/command.h"

#include <filesystem>
#include <string>
#include <vector>

namespace rrrt::app {

/// --engine and its options, checked against each other.
struct EngineChoice {
  std::string name;  ///< "local" or "slurm"
  SlurmOptions slurm;
  int jobs = 1;       ///< --jobs, local only
  bool wait = false;  ///< --wait, Slurm only
};
EngineChoice engine_of(const Args& args);

/// Runs (local) or submits (Slurm) `cells` of the plan in `dir`, and
/// collects when the runs are over. Exit status: 0, or 1 when some cells
/// still have no result after collecting.
int execute(const std::filesystem::path& dir, const BenchPlan& plan, const std::vector<std::size_t>& cells,
            const EngineChoice& engine, const Args& args);

/// `rrrt bench collect DIR [--wait]`.
int run_collect(const Args& args);
/// `rrrt bench task DIR INDEX`: one cell, as a Slurm array task runs it.
int run_task(const Args& args);
/// `rrrt bench --resume DIR`: the cells of DIR without a result.
int run_resume(const Args& args, const EngineChoice& engine);

}  // namespace rrrt::app

#pragma once
// JSON forms of a benchmark row and of a benchmark's setup: results.json
// writes them, and the per-run row files and DIR/bench.json (which
// `rrrt bench collect`, `--resume` and each Slurm task read back) hold them.
#include "rrrt/bench/report.h"

#include <nlohmann/json.hpp>

namespace rrrt::app {

nlohmann::json to_json(const BenchRun& run);
nlohmann::json to_json(const BenchSetup& setup);
/// The inverse of to_json; throws InputError naming `file` when a field is
/// missing or has the wrong type.
BenchRun bench_run_from_json(const nlohmann::json& j, const std::string& file);
BenchSetup bench_setup_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace rrrt::app

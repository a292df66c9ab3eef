// `rrrt bench --resume` and `rrrt bench collect` with the local engine (the
// Slurm engine's are in slurm_cluster_test.sh, on a real cluster): a cell
// without a result is collected as such and resumed alone; and
// --engine slurm without Slurm refuses before writing anything.
#include "support/bounded_run.h"
#include "support/scratch_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using rrrt::test::read_file;

const std::string kGood = std::string(RRRT_SOURCE_DIR) + "/tests/bad_inputs/good/good.cfg";

class BenchResume : public ::testing::Test {
 protected:
  rrrt::test::BoundedRun run(std::vector<std::string> args) {
    args.insert(args.begin(), RRRT_EXE);
    return rrrt::test::run_bounded(args, 300);
  }
  rrrt::test::ScratchDir scratch_{"rrrt_bench_resume"};
  const fs::path& dir_ = scratch_.path();
};

// Rows without the measured columns (timings, memory), in grid order.
std::vector<std::string> rows_without_timings(const fs::path& results_json) {
  std::vector<std::string> out;
  const auto results = nlohmann::json::parse(read_file(results_json));
  for (auto r : results.at("runs")) {
    for (const char* key : {"time", "wall_time", "retraction_share", "max_rss_kb"}) r.erase(key);
    out.push_back(r.dump());
  }
  return out;
}

TEST_F(BenchResume, CollectsAMissingCellAndResumesItAlone) {
  const fs::path out = dir_ / "b";
  const auto first = run({"bench", kGood, "--planners", "rrt,rrrt", "--runs", "2", "--jobs", "2", "--plan-args",
                          "--max-iterations 200", "--no-plots", "--quiet", "--out", out.string()});
  ASSERT_EQ(first.status, 0) << first.out << first.err;
  const auto complete = rows_without_timings(out / "results.json");
  ASSERT_EQ(complete.size(), 4u);

  // As if the run of rrrt seed 2 had been killed before it ended.
  ASSERT_TRUE(fs::remove(out / "runs" / "corpus-rrrt-2.row"));
  const std::string kept = read_file(out / "runs" / "corpus-rrt-1.row");
  const auto collected = run({"bench", "collect", out.string(), "--no-plots"});
  EXPECT_EQ(collected.status, 1) << collected.out << collected.err;
  EXPECT_NE(collected.out.find("1 of 4 runs have no result (1 missing)"), std::string::npos) << collected.out;
  const auto runs = nlohmann::json::parse(read_file(out / "results.json")).at("runs");
  ASSERT_EQ(runs.size(), 4u) << "a cell without a result is never dropped";
  EXPECT_EQ(runs[3].at("status"), "missing") << runs[3].dump();
  EXPECT_EQ(runs[3].at("seed"), 2);
  EXPECT_FALSE(runs[3].at("solved").get<bool>());

  const auto resumed = run({"bench", "--resume", out.string(), "--jobs", "1", "--no-plots", "--quiet"});
  ASSERT_EQ(resumed.status, 0) << resumed.out << resumed.err;
  EXPECT_NE(resumed.out.find("1 of 4 runs have no result"), std::string::npos) << resumed.out;
  EXPECT_EQ(read_file(out / "runs" / "corpus-rrt-1.row"), kept) << "a finished cell ran again";
  EXPECT_EQ(rows_without_timings(out / "results.json"), complete);

  // Nothing left: --resume only collects again.
  const auto again = run({"bench", "--resume", out.string(), "--no-plots", "--quiet"});
  EXPECT_EQ(again.status, 0) << again.out << again.err;
  EXPECT_NE(again.out.find("0 of 4 runs have no result"), std::string::npos) << again.out;
}

TEST_F(BenchResume, RefusesAFolderWithAGridAlready) {
  const fs::path out = dir_ / "b";
  ASSERT_EQ(run({"bench", kGood, "--planners", "rrt", "--runs", "1", "--plan-args", "--max-iterations 50", "--no-plots",
                 "--quiet", "--out", out.string()})
                .status,
            0);
  fs::remove(out / "results.csv");  // an interrupted run: the grid is there, the results not
  const auto again = run({"bench", kGood, "--runs", "1", "--quiet", "--out", out.string()});
  EXPECT_EQ(again.status, 2) << again.out << again.err;
  EXPECT_NE(again.err.find((out / "bench.json").string()), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
}

TEST_F(BenchResume, SlurmEngineWithoutSbatchSubmitsNothing) {
  const fs::path out = dir_ / "s";
  const auto r = rrrt::test::run_bounded({"/usr/bin/env", "PATH=/nonexistent", RRRT_EXE, "bench", kGood, "--runs", "1",
                                          "--engine", "slurm", "--out", out.string()},
                                         60);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("no 'sbatch' on the PATH"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "nothing is written when nothing can be submitted";
}

}  // namespace

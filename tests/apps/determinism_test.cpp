// Determinism: the same problem, planner, seed and options give the same
// tree and path, bit for bit, across two runs of `rrrt plan`, and `rrrt bench
// --jobs 1` gives the same per-run results as `--jobs 2`.
//
// Runs stop at an iteration budget (--max-iterations) under a time limit
// that never fires, so the outcome does not depend on the machine's speed.
// Compared: path files byte for byte, tree files byte for byte except the
// node insertion time column, and every statistic except times.
#include "support/bounded_run.h"
#include "support/scratch_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using rrrt::test::read_file;

const std::string kNotch = std::string(RRRT_SCENES_DIR) + "/notch/notch.cfg";
// A cube around a cube: both planners solve it in a few iterations.
const std::string kEasy = std::string(RRRT_SOURCE_DIR) + "/tests/bad_inputs/good/good.cfg";

// The tree file without its time column (column 4 of id,parent,tag,time,...).
std::string tree_without_times(const fs::path& p) {
  std::ifstream in(p);
  std::string line, out;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    int column = 0;
    while (std::getline(fields, field, ',')) {
      if (column++ != 3) out += field + ",";
    }
    out += "\n";
  }
  return out;
}

// Statistics with every time removed (wall-clock figures differ run to
// run), and how many path edges the background certifier had ready (it
// races the search on another core, so that too depends on the clock).
nlohmann::json stats_without_times(const fs::path& p) {
  nlohmann::json j = nlohmann::json::parse(read_file(p));
  for (auto it = j.begin(); it != j.end();) {
    const std::string key = it.key();
    const bool is_time = key == "time" || (key.size() > 5 && key.compare(key.size() - 5, 5, "_time") == 0);
    it = is_time || key == "background_certified_segments" ? j.erase(it) : std::next(it);
  }
  return j;
}

class Determinism : public ::testing::Test {
 protected:
  // One `rrrt plan` run writing path, tree and statistics under dir_/tag.*.
  rrrt::test::BoundedRun plan(const std::string& cfg, const std::string& planner, const std::string& seed,
                              const std::string& iterations, const std::string& tag) {
    const std::string stem = (dir_ / tag).string();
    return rrrt::test::run_bounded(
        {RRRT_EXE, "plan", cfg, "--planner", planner, "--seed", seed, "--max-iterations", iterations, "--time-limit",
         "600", "--path-out", stem + ".path", "--tree-out", stem + ".tree", "--stats-json", stem + ".json", "--quiet"},
        300);
  }

  void expect_same_runs(const std::string& a, const std::string& b) {
    EXPECT_EQ(tree_without_times(dir_ / (a + ".tree")), tree_without_times(dir_ / (b + ".tree")));
    EXPECT_EQ(fs::exists(dir_ / (a + ".path")), fs::exists(dir_ / (b + ".path")));
    if (fs::exists(dir_ / (a + ".path"))) {
      EXPECT_EQ(read_file(dir_ / (a + ".path")), read_file(dir_ / (b + ".path")));
    }
    EXPECT_EQ(stats_without_times(dir_ / (a + ".json")), stats_without_times(dir_ / (b + ".json")));
  }

  rrrt::test::ScratchDir scratch_{"rrrt_determinism"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(Determinism, SameSeedSameTreeAndPath) {
  struct Run {
    std::string cfg, planner, iterations;
  };
  // The easy problem is solved (paths compared); notch within these budgets
  // usually is not (big trees compared, with retraction for rrrt).
  for (const Run& run : {Run{kEasy, "rrt", "5000"}, Run{kEasy, "rrrt", "5000"}, Run{kNotch, "rrt", "1500"},
                         Run{kNotch, "rrrt", "300"}}) {
    SCOPED_TRACE(run.planner + " on " + run.cfg);
    const auto first = plan(run.cfg, run.planner, "7", run.iterations, "first");
    const auto second = plan(run.cfg, run.planner, "7", run.iterations, "second");
    ASSERT_TRUE(first.status == 0 || first.status == 1) << first.err;
    ASSERT_EQ(second.status, first.status) << second.err;
    const nlohmann::json stats = nlohmann::json::parse(read_file(dir_ / "first.json"));
    if (first.status == 1) {
      // Stopped by the budget, not by the (never firing) time limit.
      EXPECT_EQ(stats["stop_reason"], "iteration limit") << stats.dump();
      EXPECT_EQ(stats["iterations"], std::stoi(run.iterations));
      EXPECT_GT(stats["tree_size"].get<int>(), 50);
    } else {
      EXPECT_TRUE(fs::exists(dir_ / "first.path"));
    }
    if (run.cfg == kEasy) {
      EXPECT_EQ(first.status, 0) << "the easy problem is solved";
    }
    expect_same_runs("first", "second");
    // A different seed gives a different tree (the comparison can fail).
    const auto other = plan(run.cfg, run.planner, "8", run.iterations, "other");
    ASSERT_TRUE(other.status == 0 || other.status == 1) << other.err;
    EXPECT_NE(tree_without_times(dir_ / "first.tree"), tree_without_times(dir_ / "other.tree"));
  }
}

TEST_F(Determinism, BenchJobsOneAndTwoGiveTheSameRuns) {
  auto bench = [&](const std::string& jobs) {
    return rrrt::test::run_bounded({RRRT_EXE,       "bench",    kEasy,         kNotch,
                                    "--planners",   "rrt,rrrt", "--runs",      "2",
                                    "--seed",       "3",        "--jobs",      jobs,
                                    "--time-limit", "600",      "--plan-args", "--max-iterations 400",
                                    "--no-plots",   "--quiet",  "--out",       (dir_ / ("jobs" + jobs)).string()},
                                   600);
  };
  const auto one = bench("1");
  ASSERT_EQ(one.status, 0) << one.out << one.err;
  const auto two = bench("2");
  ASSERT_EQ(two.status, 0) << two.out << two.err;
  int compared = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "jobs1" / "runs")) {
    if (e.path().extension() != ".json") continue;
    const fs::path other = dir_ / "jobs2" / "runs" / e.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(stats_without_times(e.path()), stats_without_times(other)) << e.path().filename();
    ++compared;
  }
  EXPECT_EQ(compared, 8);  // 2 problems x 2 planners x 2 seeds
}

}  // namespace

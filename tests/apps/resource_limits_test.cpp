// Resource bounds: `rrrt plan --memory-limit` stops the planner cleanly (a
// defined outcome, exit 1, every output written) once its data exceed the
// limit, and `rrrt bench` reports each run's peak memory (max_rss_kb).
#include "support/bounded_run.h"
#include "support/scratch_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using rrrt::test::read_file;

const std::string kNotch = std::string(RRRT_SCENES_DIR) + "/notch/notch.cfg";
constexpr double kLimitMb = 0.25;

class ResourceLimits : public ::testing::Test {
 protected:
  rrrt::test::ScratchDir scratch_{"rrrt_resources"};
  const fs::path& dir_ = scratch_.path();
};

// Basic RRT does not solve notch 0.95 (README): it grows its tree until the
// memory limit stops it, long before the time limit.
TEST_F(ResourceLimits, PlanStopsCleanlyAtTheMemoryLimit) {
  const auto r = rrrt::test::run_bounded(
      {RRRT_EXE, "plan", kNotch, "--planner", "rrt", "--seed", "2", "--time-limit", "300", "--memory-limit",
       std::to_string(kLimitMb), "--stats-json", (dir_ / "s.json").string(), "--tree-out", (dir_ / "t.tree").string()},
      300);
  ASSERT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("not solved (memory limit)"), std::string::npos) << r.out;
  const auto stats = nlohmann::json::parse(read_file(dir_ / "s.json"));
  EXPECT_EQ(stats["status"], "memory limit");
  EXPECT_EQ(stats["stop_reason"], "memory limit");
  const double bytes = stats["memory_bytes"].get<double>();
  const double limit = kLimitMb * 1048576.0;
  EXPECT_GE(bytes, limit);
  // Checked every iteration: the overshoot is at most one growth step of the
  // tree's arrays (they double).
  EXPECT_LT(bytes, 3 * limit);
  // The tree is written whole: a comment and a header line, then one line per node.
  const std::string tree = read_file(dir_ / "t.tree");
  EXPECT_EQ(static_cast<long long>(std::count(tree.begin(), tree.end(), '\n')),
            stats["tree_size"].get<long long>() + 2);
}

TEST_F(ResourceLimits, BenchReportsPeakMemoryAndTheMemoryStop) {
  const auto r =
      rrrt::test::run_bounded({RRRT_EXE, "bench", kNotch, "--planners", "rrt", "--runs", "2", "--jobs", "2",
                               "--time-limit", "300", "--plan-args", "--memory-limit " + std::to_string(kLimitMb),
                               "--no-plots", "--quiet", "--out", (dir_ / "b").string()},
                              600);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto results = nlohmann::json::parse(read_file(dir_ / "b" / "results.json"));
  ASSERT_TRUE(results.contains("runs")) << results.dump(1);
  ASSERT_EQ(results["runs"].size(), 2u);
  for (const auto& run : results["runs"]) {
    EXPECT_EQ(run["status"], "memory limit") << run.dump();
    const double rss_kb = run["max_rss_kb"].get<double>();
    EXPECT_GT(rss_kb, 1000) << "an rrrt process holds more than 1 MB";
    EXPECT_LT(rss_kb, 4.0 * 1024 * 1024) << "far below 4 GB for a 0.25 MB tree";
  }
  // The CSV carries the same column.
  const std::string csv = read_file(dir_ / "b" / "results.csv");
  EXPECT_NE(csv.find("max_rss_kb"), std::string::npos);
}

}  // namespace

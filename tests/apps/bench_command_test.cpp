// `rrrt bench` end to end on a generated scene: every output it promises, and
// an OMPL log that OMPL's own ompl_benchmark_statistics loads.
#include <gtest/gtest.h>

#include <unistd.h>

#include "support/cli_run.h"
#include "support/scratch_dir.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using rrrt::test::read_file;

using rrrt::test::run_rrrt;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class BenchCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest -j runs this suite's tests as parallel
    // processes, and a shared folder was removed under a running bench.
    dir_ = fs::path(RRRT_BINARY_DIR) / "tests" / ("bench_command_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Notch at robot scale 0.80: RRRT solves it in about 2 s alone, so a
    // 30 s limit leaves room for a loaded machine.
    const auto gen = run_rrrt("datasets generate notch --scale 0.8 --out '" + (dir_ / "notch").string() + "' --quiet");
    ASSERT_EQ(gen.status, 0) << gen.output;
    run_ = run_rrrt("bench '" + (dir_ / "notch" / "notch.cfg").string() +
                    "' --planners birrrt,rrrt --runs 2 --time-limit 30 --jobs 2 --no-plots --quiet --out '" +
                    (dir_ / "out").string() + "'");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
  static rrrt::test::CliRun run_;
};

fs::path BenchCommand::dir_;
rrrt::test::CliRun BenchCommand::run_;

TEST_F(BenchCommand, WritesOneRowPerRunAndASummary) {
  ASSERT_EQ(run_.status, 0) << run_.output;
  const auto csv = lines_of(read_file(dir_ / "out" / "results.csv"));
  ASSERT_EQ(csv.size(), 2u + 4u) << "a comment line, the header, 2 planners x 2 seeds";
  EXPECT_EQ(csv[0].rfind("# rrrt bench", 0), 0u) << csv[0];
  EXPECT_EQ(csv[1].rfind("problem,planner,seed,status,solved,time", 0), 0u) << csv[1];
  const auto json = nlohmann::json::parse(read_file(dir_ / "out" / "results.json"));
  ASSERT_EQ(json.at("runs").size(), 4u);
  for (const auto& r : json.at("runs")) {
    EXPECT_EQ(r.at("problem"), "notch");
    if (r.at("planner") == "rrrt") {
      EXPECT_TRUE(r.at("solved").get<bool>()) << r.dump();
    }
    // Exit 0 exactly when solved (1: a defined negative outcome), the time
    // limit honoured within 5%, the memory measured.
    EXPECT_EQ(r.at("exit_code"), r.at("solved").get<bool>() ? 0 : 1) << r.dump();
    EXPECT_GT(r.at("max_rss_kb").get<long>(), 0);
    EXPECT_LE(r.at("time").get<double>(), 30 * 1.05);
  }
  const std::string summary = read_file(dir_ / "out" / "summary.txt");
  EXPECT_NE(summary.find("rrrt"), std::string::npos);
  EXPECT_NE(summary.find("rrrt                      2/2"), std::string::npos) << summary;
}

TEST_F(BenchCommand, OmplLogLoadsInOmplBenchmarkStatistics) {
  ASSERT_EQ(run_.status, 0) << run_.output;
  const fs::path log = dir_ / "out" / "ompl" / "notch.log";
  ASSERT_TRUE(fs::exists(log));
  const fs::path db = dir_ / "notch.db";
  fs::remove(db);
  const std::string script = "/usr/bin/ompl_benchmark_statistics";
  ASSERT_TRUE(fs::exists(script)) << "Debian package ompl-demos provides it (.ci/install-deps.sh)";
  const std::string out = (dir_ / "statistics.out").string();
  const int loaded = std::system(
      ("python3 " + script + " '" + log.string() + "' -d '" + db.string() + "' > '" + out + "' 2>&1").c_str());
  const std::string text = read_file(out);
  ASSERT_EQ(loaded, 0) << text;
  EXPECT_EQ(text.find("Traceback"), std::string::npos) << text;
  // The database holds both planners' runs; RRRT solved both.
  const std::string query =
      "python3 -c \"import sqlite3,sys; d=sqlite3.connect(sys.argv[1]); "
      "print(*d.execute('SELECT plannerConfigs.name, COUNT(*), SUM(runs.solved) FROM runs JOIN "
      "plannerConfigs ON runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name "
      "ORDER BY plannerConfigs.name').fetchall())\" '" +
      db.string() + "' > '" + out + "' 2>&1";
  ASSERT_EQ(std::system(query.c_str()), 0) << read_file(out);
  const std::string rows = read_file(out);
  EXPECT_NE(rows.find("'rrrt', 2, 2"), std::string::npos) << rows;
  EXPECT_NE(rows.find("'birrrt', 2, "), std::string::npos) << rows;
}

TEST_F(BenchCommand, RefusesAnOutputFolderWithResults) {
  ASSERT_EQ(run_.status, 0) << run_.output;
  const auto again = run_rrrt("bench '" + (dir_ / "notch" / "notch.cfg").string() +
                              "' --runs 1 --time-limit 1 --quiet --out '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_NE(again.output.find((dir_ / "out").string()), std::string::npos) << again.output;
}

}  // namespace

// The OMPL.app baseline in bench: solved as OMPL says, and the summary counts
// the solved paths that collide when certified. Here every path collides: a
// plate 0.01 thick spans the whole volume between start and goal, and the
// cfg's longest_valid_segment_fraction = 0.5 (applied as OMPL.app applies it)
// makes OMPL's discrete check look at a motion's ends only.
TEST(BenchBaseline, CountsTheSolvedBaselinePathsThatCollide) {
  rrrt::test::ScratchDir dir("rrrt_bench_baseline");
  std::ofstream(dir.path() / "cube.off") << "OFF\n8 12 0\n-0.4 -0.4 -0.4\n0.4 -0.4 -0.4\n-0.4 0.4 -0.4\n0.4 0.4 -0.4\n"
                                            "-0.4 -0.4 0.4\n0.4 -0.4 0.4\n-0.4 0.4 0.4\n0.4 0.4 0.4\n"
                                            "3 0 2 3\n3 0 3 1\n3 4 5 7\n3 4 7 6\n3 0 1 5\n3 0 5 4\n"
                                            "3 2 6 7\n3 2 7 3\n3 0 4 6\n3 0 6 2\n3 1 3 7\n3 1 7 5\n";
  std::ofstream(dir.path() / "plate.off") << "OFF\n8 12 0\n-0.005 -10 -10\n0.005 -10 -10\n-0.005 10 -10\n0.005 10 -10\n"
                                             "-0.005 -10 10\n0.005 -10 10\n-0.005 10 10\n0.005 10 10\n"
                                             "3 0 2 3\n3 0 3 1\n3 4 5 7\n3 4 7 6\n3 0 1 5\n3 0 5 4\n"
                                             "3 2 6 7\n3 2 7 3\n3 0 4 6\n3 0 6 2\n3 1 3 7\n3 1 7 5\n";
  std::ofstream(dir.path() / "plate.cfg")
      << "[problem]\nname = plate\nrobot = cube.off\nworld = plate.off\n"
         "start.x = -3\nstart.y = 0\nstart.z = 0\nstart.theta = 0\nstart.axis.x = 1\nstart.axis.y = 0\nstart.axis.z = "
         "0\n"
         "goal.x = 3\ngoal.y = 0\ngoal.z = 0\ngoal.theta = 0\ngoal.axis.x = 1\ngoal.axis.y = 0\ngoal.axis.z = 0\n"
         "volume.min.x = -4\nvolume.min.y = -4\nvolume.min.z = -4\nvolume.max.x = 4\nvolume.max.y = 4\nvolume.max.z = "
         "4\n"
         "longest_valid_segment_fraction = 0.5\n";
  const auto out = dir.path() / "out";
  const auto r =
      run_rrrt("bench '" + (dir.path() / "plate.cfg").string() +
               "' --planners omplapp:RRTConnect --runs 2 --time-limit 10 --jobs 1 --no-plots --quiet --out '" +
               out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto json = nlohmann::json::parse(read_file(out / "results.json"));
  ASSERT_EQ(json.at("runs").size(), 2u);
  for (const auto& run : json.at("runs")) {
    EXPECT_TRUE(run.at("baseline").get<bool>()) << run.dump();
    EXPECT_TRUE(run.at("solved").get<bool>()) << run.dump();  // OMPL's answer
    EXPECT_FALSE(run.at("certified").get<bool>()) << run.dump();
    EXPECT_EQ(run.at("path_check").get<std::string>().rfind("collides at segment ", 0), 0u) << run.dump();
  }
  const std::string summary = read_file(out / "summary.txt");
  EXPECT_NE(summary.find("omplapp:RRTConnect"), std::string::npos) << summary;
  EXPECT_NE(summary.find("2/2"), std::string::npos) << summary;
  EXPECT_NE(summary.rfind(" 2/2\n"), std::string::npos) << summary;  // the collide column, last
  EXPECT_NE(read_file(out / "results.csv").find(",0,\"collides at segment "), std::string::npos);
}

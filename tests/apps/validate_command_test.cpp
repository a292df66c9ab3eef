// Runs the rrrt program (RRRT_EXE): `rrrt validate`.
#include "datasets/path_file.h"
#include "support/shared_data.h"

#include <gtest/gtest.h>

#include "support/cli_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using rrrt::test::CliRun;
CliRun run(const std::string& args) { return rrrt::test::run_rrrt(args); }

bool matches(const std::string& text, const std::string& pattern) {
  return std::regex_search(text, std::regex(pattern));
}

fs::path temp_dir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("rrrt_validate_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

TEST(ValidateCommand, DegenerateSuiteTableAndCsv) {
  const fs::path dir = temp_dir("suite");
  const std::string csv = (dir / "suite.csv").string();
  const CliRun r = run("validate --suite degenerate --quiet --csv '" + csv + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "case +truth +distance +cgal +cgal dist +fcl +fcl dist +cgal ok +fcl ok")) << r.output;
  EXPECT_TRUE(matches(r.output, "\\nrobot_inside_closed_box +collide +0 +collide")) << r.output;
  // The exact backend agrees with the ground truth in every case.
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(r.output, m, std::regex("(\\d+) cases: cgal agrees with the exact ground truth in (\\d+)")));
  EXPECT_EQ(m[1], m[2]);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "case,category,truth,truth_squared_distance,cgal,cgal_distance,fcl,fcl_distance");
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(std::to_string(lines), m[1].str());
  fs::remove_all(dir);
}

TEST(ValidateCommand, AlphaNearContactPosesAndReplayFile) {
  const std::string cfg = rrrt::test::omplapp_dir() + "/alpha-1.5.cfg";
  RRRT_REQUIRE_SHARED_FILE(cfg);
  const fs::path dir = temp_dir("alpha");
  const std::string csv = (dir / "d.csv").string(), path = (dir / "d.path").string();
  const CliRun r =
      run("validate '" + cfg + "' --samples 30 --seed 3 --quiet --csv '" + csv + "' --path-out '" + path + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "\\nuniform +30 ")) << r.output;
  EXPECT_TRUE(matches(r.output, "\\nnear-contact +30 ")) << r.output;
  EXPECT_TRUE(matches(r.output, "\\ncollision +[0-9.]+ us +[0-9.]+ us +[0-9.]+")) << r.output;
  EXPECT_TRUE(matches(r.output, "\\ndistance +[0-9.]+ us +[0-9.]+ us +[0-9.]+")) << r.output;
  // CSV: one row per disagreement; the .path file holds the same poses.
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,z,qx,qy,qz,qw,set,index,exact,fcl,exact_distance,fcl_distance");
  std::size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  if (rows > 0) {
    EXPECT_EQ(rrrt::datasets::read_path(path).size(), rows);
    // rrrt check reads the replay file (exit 1: some pose collides).
    const CliRun check = run("check '" + cfg + "' --path '" + path + "' --quiet");
    EXPECT_TRUE(check.status == 0 || check.status == 1) << check.output;
  }
  // Same seed, same output (timings aside).
  const CliRun again = run("validate '" + cfg + "' --samples 30 --seed 3 --quiet");
  auto table = [](const std::string& out) { return out.substr(0, out.find("per query")); };
  EXPECT_EQ(table(again.output), table(r.output));
  fs::remove_all(dir);
}

TEST(ValidateCommand, BadInput) {
  EXPECT_EQ(run("validate --suite nonsense").status, 2);
  EXPECT_TRUE(matches(run("validate --suite nonsense").output, "unknown suite 'nonsense'"));
  EXPECT_EQ(run("validate /nonexistent/problem.cfg --samples 3").status, 2);
  EXPECT_EQ(run("validate --samples 0 x.cfg").status, 2);
  const fs::path dir = temp_dir("bad");
  const CliRun r =
      run("validate --suite degenerate --quiet --csv '" + (dir / "no" / "such" / "dir.csv").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir / "no"));
  fs::remove_all(dir);
}

}  // namespace

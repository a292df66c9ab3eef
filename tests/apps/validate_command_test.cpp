// Runs the rrrt program (RRRT_EXE): `rrrt validate`.
#include "datasets/path_file.h"
#include "support/shared_data.h"

#include <gtest/gtest.h>

#include "support/cli_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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

#if RRRT_WITH_BULLET
std::vector<std::string> csv_rows(const std::string& file, std::string& header) {
  std::ifstream in(file);
  std::getline(in, header);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  return rows;
}

// The generated notch scene (no shared data needed), both approximate
// backends on the same poses: one table, a CSV naming the backend, the
// replay file and the plot.
TEST(ValidateCommand, SeveralBackendsOneTable) {
  const std::string cfg = std::string(RRRT_SCENES_DIR) + "/notch/notch.cfg";
  const fs::path dir = temp_dir("several");
  const std::string csv = (dir / "d.csv").string(), path = (dir / "d.path").string();
  const std::string plot = (dir / "p.png").string();
  const std::string args = "validate '" + cfg + "' --backends fcl,bullet --samples 30 --seed 2 --quiet";
  const CliRun r = run(args + " --csv '" + csv + "' --path-out '" + path + "' --plot '" + plot + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output, "approximate = fcl, bullet")) << r.output;
  EXPECT_TRUE(matches(r.output, "\\nbackend +poses +count +exact hits +agree +rate +false \\+ +false - +max dist err"))
      << r.output;
  for (const std::string backend : {"fcl", "bullet"})
    for (const std::string set : {"uniform +30", "near-contact +30", "all +60"})
      EXPECT_TRUE(matches(r.output, "\\n" + backend + " +" + set + " ")) << backend << " " << set << r.output;
  EXPECT_TRUE(matches(r.output, "\\nbullet +all +60 .* no query +[0-9.]+ us +[0-9.]+\\n")) << r.output;
  EXPECT_TRUE(matches(r.output, "\\ncgal +all +60 +reference +[0-9.]+ us +1.00\\n")) << r.output;
  std::string header;
  const auto rows = csv_rows(csv, header);
  EXPECT_EQ(header, "x,y,z,qx,qy,qz,qw,set,index,backend,exact,approximate,exact_distance,approximate_distance");
  std::set<std::string> indices;
  for (const auto& row : rows) {
    EXPECT_TRUE(matches(row, "^([^,]+,){7}(uniform|near-contact),[0-9]+,(fcl|bullet),(free,collide|collide,free),"))
        << row;
    std::vector<std::string> fields;
    std::stringstream in(row);
    for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
    indices.insert(fields.at(8));
  }
  if (!rows.empty()) {
    EXPECT_EQ(rrrt::datasets::read_path(path).size(), indices.size());
    const CliRun check = run("check '" + cfg + "' --path '" + path + "' --backend bullet --quiet");
    EXPECT_TRUE(check.status == 0 || check.status == 1) << check.output;
  }
  // The plot and the poses it was drawn from: every pose, each backend's answer.
  EXPECT_TRUE(fs::exists(plot)) << r.output;
  const auto poses = csv_rows((dir / "p.poses.csv").string(), header);
  EXPECT_EQ(header, "index,set,exact,exact_clearance,fcl,bullet");
  EXPECT_EQ(poses.size(), 60u);
  // Same seed, same disagreements.
  const CliRun again = run(args + " --csv '" + (dir / "again.csv").string() + "'");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(csv_rows((dir / "again.csv").string(), header), rows);
  fs::remove_all(dir);
}

// The degenerate suite catches Bullet's false collision across a gap of
// 1e-20 (its GJK's tolerance on zero-margin triangles): the regression case
// of the report.
TEST(ValidateCommand, DegenerateSuiteWithBullet) {
  const fs::path dir = temp_dir("suite_bullet");
  const std::string csv = (dir / "suite.csv").string();
  const CliRun r = run("validate --suite degenerate --backends fcl,bullet --quiet --csv '" + csv + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(matches(r.output,
                      "case +truth +distance +cgal +cgal dist +fcl +fcl dist +bullet +bullet dist +cgal ok "
                      "+fcl ok +bullet ok"))
      << r.output;
  EXPECT_TRUE(
      matches(r.output, "\\nvertex_above_face_1e-20 +free +1e-20 +free +1e-20 +free +0 +collide +- +yes +yes +NO"))
      << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.output, m,
      std::regex("(\\d+) cases: cgal agrees with the exact ground truth in (\\d+), fcl in \\d+, bullet in "
                 "(\\d+)")));
  EXPECT_EQ(m[1], m[2]);
  EXPECT_LT(std::stoi(m[3]), std::stoi(m[1]));
  std::string header;
  const auto rows = csv_rows(csv, header);
  EXPECT_EQ(header,
            "case,category,truth,truth_squared_distance,cgal,cgal_distance,fcl,fcl_distance,bullet,bullet_distance");
  EXPECT_EQ(std::to_string(rows.size()), m[1].str());
  const auto it = std::find_if(rows.begin(), rows.end(),
                               [](const std::string& row) { return row.rfind("vertex_above_face_1e-20,", 0) == 0; });
  ASSERT_NE(it, rows.end());
  EXPECT_TRUE(matches(*it, ",free,[^,]+,free,[^,]+,free,[^,]+,collide,nan$")) << *it;
  fs::remove_all(dir);
}
#endif

TEST(ValidateCommand, BadInput) {
  EXPECT_EQ(run("validate --suite nonsense").status, 2);
  EXPECT_TRUE(matches(run("validate --suite nonsense").output, "unknown suite 'nonsense'"));
  EXPECT_EQ(run("validate /nonexistent/problem.cfg --samples 3").status, 2);
  EXPECT_EQ(run("validate --samples 0 x.cfg").status, 2);
  const CliRun exact = run("validate x.cfg --backends cgal");
  EXPECT_EQ(exact.status, 2);
  EXPECT_TRUE(matches(exact.output, "--backends: 'cgal' is the exact reference")) << exact.output;
  EXPECT_EQ(run("validate x.cfg --backends fcl,fcl").status, 2);
  EXPECT_EQ(run("validate --suite degenerate --backends nope").status, 2);
  const fs::path dir = temp_dir("bad");
  const CliRun r =
      run("validate --suite degenerate --quiet --csv '" + (dir / "no" / "such" / "dir.csv").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir / "no"));
  fs::remove_all(dir);
}

}  // namespace

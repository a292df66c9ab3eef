// rrrt datasets list / generate, run as a program.
#include <gtest/gtest.h>

#include "support/cli_run.h"

#include <sys/wait.h>

#include <unistd.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

using rrrt::test::CliRun;
CliRun run(const std::string& args) { return rrrt::test::run_rrrt(args); }

fs::path temp_dir() {
  const fs::path p = fs::temp_directory_path() / ("rrrt_datasets_cmd_" + std::to_string(::getpid()) + "_" +
                                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(p);
  return p;
}

}  // namespace

TEST(DatasetsCommand, ListShowsEveryScenePaperCountsAndParameters) {
  const CliRun r = run("datasets list");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* name : {"notch:", "torus:", "flange:", "alpha:"}) EXPECT_NE(r.output.find(name), std::string::npos);
  EXPECT_NE(r.output.find("--scale 0.8 to 0.95, default 0.95"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("triangles: robot 28 (paper 28), obstacles 792 in 3 (paper 756 in 3)"), std::string::npos);
  EXPECT_NE(r.output.find("triangles: robot 20 (paper 20), obstacles 5760 in 2 (paper 5760 in 2)"), std::string::npos);
}

TEST(DatasetsCommand, GenerateWritesTheFourFiles) {
  const fs::path out = temp_dir();
  const CliRun r = run("datasets generate notch --scale 0.9 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"notch.cfg", "notch_robot.obj", "notch_env.obj", "notch-witness.path"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(out)) entries += e.is_regular_file() || e.is_directory() ? 1 : 0;
  EXPECT_EQ(entries, 4u);
  const CliRun check = run("mesh-info " + (out / "notch_env.obj").string());
  EXPECT_EQ(check.status, 0) << check.output;
  EXPECT_NE(check.output.find("triangles:              792"), std::string::npos) << check.output;
  fs::remove_all(out);
}

TEST(DatasetsCommand, BadInputExitsTwoAndWritesNothing) {
  const fs::path out = temp_dir();
  const std::pair<std::string, std::string> cases[] = {
      {"datasets generate bugtrap --out " + out.string(), "unknown scene 'bugtrap'"},
      {"datasets generate notch --scale 0.5 --out " + out.string(), "--scale 0.5 is out of range"},
      {"datasets generate notch --scale abc --out " + out.string(), "'abc' is not a number"},
      {"datasets generate alpha --clearance 0.5 --out " + out.string(), "--clearance 0.5 is out of range"},
      {"datasets generate torus --scale 0.9 --out " + out.string(), "has no parameter --scale"},
      {"datasets generate flange", "missing --out DIR"},
      {"datasets generate --out " + out.string(), "missing scene NAME"},
      {"datasets frobnicate", "unknown action 'frobnicate'"},
      {"datasets list --out " + out.string(), "applies to 'generate' only"},
      {"datasets generate notch --out /proc/rrrt_no/out", "cannot create output folder"},
  };
  for (const auto& [args, message] : cases) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

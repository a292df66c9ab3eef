// The scene cache as a user meets it: `rrrt check` with --cache-dir writes
// the cache, maps it the next time, rebuilds a stale one (a mesh file
// changed) and a corrupt one (bytes flipped) saying so, and answers as
// --no-cache does every time.
#include "support/cli_run.h"
#include "support/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

class SceneCacheCli : public ::testing::Test {
 protected:
  void SetUp() override {
    write_world(0);
    std::ofstream(dir_.path() / "robot.off") << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n"
                                                "3 1 2 3\n";
    std::ofstream(dir_.path() / "p.cfg")
        << "[problem]\nname = cached\nrobot = robot.off\nworld = world.off\n"
           "start.x = 0\nstart.y = 0\nstart.z = 0\nstart.theta = 0\nstart.axis.x = 1\nstart.axis.y = 0\n"
           "start.axis.z = 0\ngoal.x = 5\ngoal.y = 0\ngoal.z = 0\ngoal.theta = 0\ngoal.axis.x = 1\ngoal.axis.y = 0\n"
           "goal.axis.z = 0\nvolume.min.x = -10\nvolume.min.y = -10\nvolume.min.z = -10\n"
           "volume.max.x = 10\nvolume.max.y = 10\nvolume.max.z = 10\n";
  }
  // A wall at x = `x` (the goal at x = 5 collides with it when x = 5).
  void write_world(double x) {
    const std::string v = std::to_string(x);
    std::ofstream(dir_.path() / "world.off") << "OFF\n3 1 0\n"
                                             << v << " -10 -10\n"
                                             << v << " 10 -10\n"
                                             << v << " 0 10\n3 0 1 2\n";
  }
  rrrt::test::CliRun check(const std::string& cache) {
    return rrrt::test::run_rrrt("check '" + (dir_.path() / "p.cfg").string() + "' --start --goal " + cache);
  }
  std::string cached() { return "--cache-dir '" + (dir_.path() / "cache").string() + "'"; }
  // What --no-cache says (the answers every cached run must give).
  std::string fresh() {
    const auto r = check("--no-cache");
    EXPECT_EQ(r.status, 0) << r.output;
    return r.output;
  }
  void flip_bytes_of_entries(const std::string& kind) {
    for (const auto& f : fs::directory_iterator(dir_.path() / "cache")) {
      if (f.path().filename().string().rfind(kind, 0) != 0) continue;
      std::fstream file(f.path(), std::ios::in | std::ios::out | std::ios::binary);
      const auto at = static_cast<std::streamoff>(fs::file_size(f.path()) - 3);
      file.seekg(at);
      const char c = static_cast<char>(file.get());
      file.seekp(at);
      file.put(static_cast<char>(~c));
    }
  }
  rrrt::test::ScratchDir dir_{"rrrt_scene_cache_cli"};
};

TEST_F(SceneCacheCli, StaleAndCorruptEntriesAreRebuiltWithTheSameAnswers) {
  const std::string answers = fresh();
  EXPECT_NE(answers.find("goal: free"), std::string::npos) << answers;
  auto r = check(cached());  // writes the cache
  EXPECT_EQ(r.output, answers);
  EXPECT_FALSE(fs::is_empty(dir_.path() / "cache"));
  r = check(cached());  // maps it
  EXPECT_EQ(r.output, answers);

  write_world(5);  // the mesh file changed: the goal now collides
  const std::string moved = fresh();
  EXPECT_NE(moved.find("goal: in collision"), std::string::npos) << moved;
  r = check(cached());
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("stale: its meshes changed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("goal: in collision"), std::string::npos) << r.output;
  r = check(cached());  // rebuilt: nothing to say
  EXPECT_EQ(r.output, moved);

  flip_bytes_of_entries("exact-scene-");
  flip_bytes_of_entries("mesh-");
  r = check(cached());
  EXPECT_NE(r.output.find("corrupt: checksum mismatch"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("goal: in collision"), std::string::npos) << r.output;
  EXPECT_EQ(check(cached()).output, moved);
}

TEST_F(SceneCacheCli, BenchWarmsTheCacheBeforeItsRuns) {
  write_world(3);
  const auto r = rrrt::test::run_rrrt("bench '" + (dir_.path() / "p.cfg").string() +
                                      "' --planners rrt --runs 2 --time-limit 1 --jobs 1 --no-plots --out '" +
                                      (dir_.path() / "bench").string() + "' " + cached());
  EXPECT_TRUE(r.status == 0 || r.status == 1) << r.output;
  EXPECT_NE(r.output.find("scene cache warmed in"), std::string::npos) << r.output;
  std::size_t scenes = 0;
  for (const auto& f : fs::directory_iterator(dir_.path() / "cache"))
    scenes += f.path().filename().string().rfind("exact-scene-", 0) == 0;
  EXPECT_EQ(scenes, 1u);
}

TEST_F(SceneCacheCli, NoCacheAndCacheDirTogetherAreABadUsage) {
  const auto r = check("--no-cache " + cached());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--no-cache and --cache-dir"), std::string::npos) << r.output;
}

}  // namespace

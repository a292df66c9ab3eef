// The scene cache (geometry/scene_cache.h) through the exact backend: a
// scene built with the cache on is stored, the next backend maps it, and
// every answer is the one a backend built without the cache gives; a stale
// entry (changed meshes, another program) and a corrupt one (flipped
// bytes, a truncated file) are reported and rebuilt, never used.
#include "geometry/scene_cache.h"
#include "geometry/collision_backend.h"
#include "support/scratch_dir.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;
using rrrt::geometry::Scene;

// A torus world (closed: containment counts) and a small box robot.
Scene test_scene() {
  Scene scene;
  scene.robot = rrrt::test::box_mesh(Eigen::Vector3d(-0.2, -0.2, -0.2), Eigen::Vector3d(0.2, 0.2, 0.2));
  scene.robot.name = "robot";
  scene.obstacles.push_back(rrrt::test::torus_mesh(2.0, 0.5, 40, 20));
  scene.obstacles.back().name = "world";
  return scene;
}

// Collision, distance and clearance answers at fixed random poses.
std::string answers(const Scene& scene) {
  const auto backend = rrrt::geometry::make_collision_backend("cgal", scene);
  std::mt19937 rng(11);
  std::string out;
  for (int k = 0; k < 60; ++k) {
    const auto pose = rrrt::test::random_pose(rng, -3, 3);
    rrrt::geometry::CollisionResult c;
    backend->collide(pose, {}, c);
    rrrt::geometry::DistanceResult d;
    backend->distance(pose, {}, d);
    rrrt::geometry::ClearanceRequest request;
    request.translation = 0.1;
    request.sweep = Eigen::Vector3d(0.3, 0, 0);
    request.angular = 0.2;
    rrrt::geometry::ClearanceResult r;
    backend->clearance(pose, request, r);
    char line[200];
    std::snprintf(line, sizeof line, "%d %d %.17g %d %d %.17g %llu\n", c.in_collision, c.by_containment, d.distance,
                  static_cast<int>(r.clear), static_cast<int>(r.in_collision), r.reach,
                  static_cast<unsigned long long>(c.tests + d.tests + r.tests));
    out += line;
  }
  return out;
}

class SceneCacheTest : public ::testing::Test {
 protected:
  void SetUp() override { use_cache("rrrt test 1"); }
  void TearDown() override { rrrt::geometry::set_scene_cache_settings({}); }
  void use_cache(const std::string& program) {
    rrrt::geometry::SceneCacheSettings s;
    s.enabled = true;
    s.dir = dir_.path().string();
    s.program = program;
    rrrt::geometry::set_scene_cache_settings(s);
  }
  // The one exact-scene entry in the cache folder.
  fs::path entry() const {
    for (const auto& f : fs::directory_iterator(dir_.path()))
      if (f.path().filename().string().rfind("exact-scene-", 0) == 0) return f.path();
    ADD_FAILURE() << "no exact-scene entry in " << dir_.path();
    return {};
  }
  fs::path entry_other_than(const fs::path& other) const {
    for (const auto& f : fs::directory_iterator(dir_.path()))
      if (f.path().filename().string().rfind("exact-scene-", 0) == 0 && f.path() != other) return f.path();
    ADD_FAILURE() << "no second exact-scene entry in " << dir_.path();
    return {};
  }
  // Answers with the cache (capturing what it says on stderr) and without.
  void expect_same_answers(const Scene& scene, const std::string& said) {
    ::testing::internal::CaptureStderr();
    const std::string cached = answers(scene);
    const std::string message = ::testing::internal::GetCapturedStderr();
    if (said.empty())
      EXPECT_EQ(message, "");
    else
      EXPECT_NE(message.find(said), std::string::npos) << message;
    rrrt::geometry::SceneCacheSettings off = rrrt::geometry::scene_cache_settings();
    off.enabled = false;
    rrrt::geometry::set_scene_cache_settings(off);
    EXPECT_EQ(cached, answers(scene));
    off.enabled = true;
    rrrt::geometry::set_scene_cache_settings(off);
  }
  rrrt::test::ScratchDir dir_{"rrrt_scene_cache"};
};

TEST_F(SceneCacheTest, StoredThenMappedWithTheSameAnswers) {
  const Scene scene = test_scene();
  expect_same_answers(scene, "");  // built and stored
  const auto written = fs::last_write_time(entry());
  expect_same_answers(scene, "");  // mapped: nothing rewritten
  EXPECT_EQ(fs::last_write_time(entry()), written);
}

TEST_F(SceneCacheTest, ChangedMeshesMakeTheEntryStale) {
  Scene scene = test_scene();
  expect_same_answers(scene, "");
  scene.obstacles[0].vertices[0].x() += 0.25;  // same names, other contents
  expect_same_answers(scene, "stale: its meshes changed");
  expect_same_answers(scene, "");  // rebuilt and stored again
}

TEST_F(SceneCacheTest, AnotherProgramHasItsOwnEntries) {
  const Scene scene = test_scene();
  expect_same_answers(scene, "");
  const fs::path first = entry(), saved = dir_.path() / "saved";
  fs::copy_file(first, saved);
  use_cache("rrrt test 2");
  expect_same_answers(scene, "");  // not the first program's entry: a miss, nothing to report
  const fs::path second = entry_other_than(first);
  // The first program's file under the second's name: stale, rebuilt.
  fs::copy_file(saved, second, fs::copy_options::overwrite_existing);
  expect_same_answers(scene, "stale: written by rrrt test 1");
  expect_same_answers(scene, "");
}

TEST_F(SceneCacheTest, FlippedBytesMakeTheEntryCorrupt) {
  const Scene scene = test_scene();
  expect_same_answers(scene, "");
  const fs::path file = entry();
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    const auto size = static_cast<std::streamoff>(fs::file_size(file));
    for (std::streamoff at : {size / 2, size / 3, size - 5}) {
      f.seekg(at);
      const char c = static_cast<char>(f.get());
      f.seekp(at);
      f.put(static_cast<char>(c ^ 0x5a));
    }
  }
  expect_same_answers(scene, "corrupt: checksum mismatch");
  expect_same_answers(scene, "");
}

TEST_F(SceneCacheTest, ATruncatedEntryIsCorrupt) {
  const Scene scene = test_scene();
  expect_same_answers(scene, "");
  fs::resize_file(entry(), fs::file_size(entry()) - 100);
  expect_same_answers(scene, "corrupt: payload of");
  fs::resize_file(entry(), 20);
  expect_same_answers(scene, "corrupt: header ends early");
}

TEST(StreamHash, PiecesHashAsTheWhole) {
  std::string bytes;
  for (int i = 0; i < 1000; ++i) bytes.push_back(static_cast<char>(i * 37));
  rrrt::geometry::StreamHash pieces;
  for (std::size_t at = 0, step = 1; at < bytes.size(); at += step, step = step % 45 + 7)
    pieces.update(bytes.data() + at, std::min(step, bytes.size() - at));
  EXPECT_EQ(pieces.digest(), rrrt::geometry::hash_bytes(bytes.data(), bytes.size()));
  bytes[500] ^= 1;
  EXPECT_NE(pieces.digest(), rrrt::geometry::hash_bytes(bytes.data(), bytes.size()));
}

}  // namespace

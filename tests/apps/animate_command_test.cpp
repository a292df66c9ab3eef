// `rrrt render --animate` end to end on the generated notch scene: a 10 s,
// 30 fps MP4 of its certified path with the tree's growth, checked with
// FFmpeg's own ffprobe and ffmpeg (frame count, size, codec; a frame decoded
// back against the still `rrrt render --robot-at` of the same pose), the
// other formats, and the bad options (exit 2, nothing written).
#include "render/image.h"

#include <gtest/gtest.h>

#include "support/cli_run.h"
#include "support/scratch_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using rrrt::render::Image;
using rrrt::test::run_rrrt;

const std::string kNotch = std::string(RRRT_SCENES_DIR) + "/notch/notch.cfg";

/// Runs a shell command, returning its stdout ("" and status != 0 on failure).
int shell(const std::string& command, std::string* out = nullptr) {
  std::string text;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return -1;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) text.append(buffer, n);
  const int status = ::pclose(pipe);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// FFmpeg's programs (Debian package ffmpeg): a test without them fails
/// under CI=true and is skipped otherwise.
bool have_ffmpeg_programs() { return shell("command -v ffprobe >/dev/null && command -v ffmpeg >/dev/null") == 0; }

/// Whether this rrrt encodes videos (RRRT_WITH_FFMPEG: `rrrt --version` lists FFmpeg).
bool rrrt_encodes_videos() { return run_rrrt("--version").output.find("\n  FFmpeg ") != std::string::npos; }

#define REQUIRE_VIDEOS()                                                                \
  do {                                                                                  \
    if (!rrrt_encodes_videos()) GTEST_SKIP() << "rrrt built with RRRT_WITH_FFMPEG=OFF"; \
  } while (0)

#define REQUIRE_FFMPEG_PROGRAMS()                                                       \
  do {                                                                                  \
    REQUIRE_VIDEOS();                                                                   \
    if (!have_ffmpeg_programs()) {                                                      \
      const char* ci = std::getenv("CI");                                               \
      if (ci && std::string(ci) == "true") FAIL() << "ffprobe/ffmpeg missing under CI"; \
      GTEST_SKIP() << "ffprobe/ffmpeg missing (Debian package ffmpeg)";                 \
    }                                                                                   \
  } while (0)

/// ffprobe's key=value report of the first video stream, frames counted.
std::map<std::string, std::string> probe(const fs::path& video) {
  std::string text;
  shell(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames,r_frame_rate -of default=noprint_wrappers=1 '" +
          video.string() + "'",
      &text);
  std::map<std::string, std::string> out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (const auto eq = line.find('='); eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 1);
  return out;
}

/// Frame `index` (from 0) of a video, decoded by ffmpeg to RGB.
Image decode_frame(const fs::path& video, int index, const fs::path& png) {
  const std::string cmd = "ffmpeg -v error -y -i '" + video.string() + "' -vf 'select=eq(n\\," + std::to_string(index) +
                          ")' -vframes 1 '" + png.string() + "'";
  EXPECT_EQ(shell(cmd), 0) << cmd;
  return rrrt::render::read_png(png.string());
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

/// Largest channel difference at a pixel.
int pixel_difference(const Image& a, const Image& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])));
  return d;
}

class AnimateCommand : public ::testing::Test {
 protected:
  rrrt::test::ScratchDir dir_{"rrrt_animate"};
  fs::path file(const std::string& name) const { return dir_.path() / name; }

  /// notch's certified path and its tree (with insertion times).
  void plan_notch() {
    const auto r = run_rrrt("plan " + kNotch + " --seed 1 --quiet --path-out " + file("notch.path").string() +
                            " --tree-out " + file("notch.tree").string());
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_NE(r.output.find("certified"), std::string::npos) << r.output;
  }
  std::string still(const std::string& pose, const std::string& png) const {
    return "render " + kNotch + " --path " + file("notch.path").string() + " --tree " + file("notch.tree").string() +
           " --ghosts 0 --fit scene --size 320x240 --supersample 1 --quiet --robot-at " + pose + " --out " +
           file(png).string();
  }
};

TEST_F(AnimateCommand, NotchPathWithTheTreesGrowthAsMp4) {
  REQUIRE_FFMPEG_PROGRAMS();
  plan_notch();
  const fs::path video = file("notch.mp4");
  const auto r = run_rrrt("render " + kNotch + " --path " + file("notch.path").string() + " --tree " +
                          file("notch.tree").string() + " --grow --animate " + video.string() +
                          " --fps 30 --duration 10 --size 320x240 --supersample 1 --fit scene --poses-out " +
                          file("frames.path").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("wrote .*notch.mp4 \\(mp4, 320x240, 300 frames at 30 fps, .*"
                                                     "tree 2035 nodes\\) in .* ms a frame drawn")))
      << r.output;
  EXPECT_FALSE(fs::exists(video.string() + ".tmp"));

  const auto info = probe(video);
  EXPECT_EQ(info.at("codec_name"), "h264");
  EXPECT_EQ(info.at("width"), "320");
  EXPECT_EQ(info.at("height"), "240");
  EXPECT_EQ(info.at("nb_read_frames"), "300");
  EXPECT_EQ(info.at("r_frame_rate"), "30/1");

  // One pose a frame: the robot waits at the start while the tree grows
  // (the first half), then moves to the goal.
  const auto poses = lines_of(file("frames.path"));
  ASSERT_EQ(poses.size(), 300u);
  EXPECT_EQ(poses[0], poses[149]);
  EXPECT_NE(poses[150], poses[299]);

  // Frame 225 against the still of its pose, where the robot is: the pixels
  // that differ between the stills of poses 225 and 260.
  const int k = 225;
  ASSERT_EQ(run_rrrt(still(poses[k], "at.png")).status, 0);
  ASSERT_EQ(run_rrrt(still(poses[260], "other.png")).status, 0);
  const Image frame = decode_frame(video, k, file("frame.png"));
  const Image at = rrrt::render::read_png(file("at.png").string());
  const Image other = rrrt::render::read_png(file("other.png").string());
  ASSERT_EQ(frame.width, 320);
  ASSERT_EQ(frame.height, 240);
  long long robot = 0, near_at = 0, near_other = 0, total = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      total += pixel_difference(frame, at, x, y);
      if (pixel_difference(at, other, x, y) <= 60) continue;
      ++robot;
      near_at += pixel_difference(frame, at, x, y) <= 40;
      near_other += pixel_difference(frame, other, x, y) <= 40;
    }
  std::cout << "robot pixels " << robot << ", matching its still " << near_at << ", the other pose's " << near_other
            << ", mean difference " << static_cast<double>(total) / (320 * 240) << "\n";
  ASSERT_GT(robot, 50) << "the two poses draw the robot apart";
  EXPECT_GT(near_at, robot * 7 / 10) << "the frame shows the robot where the still of its pose does";
  EXPECT_LT(near_other, robot * 2 / 10) << "and not where the other pose's still does";
  EXPECT_LT(static_cast<double>(total) / (320 * 240), 3.0) << "mean difference over the whole frame (0-255)";

  // Growth: an early frame shows fewer tree pixels than the last growth frame.
  const Image early = decode_frame(video, 10, file("early.png"));
  const Image grown = decode_frame(video, 149, file("grown.png"));
  long long changed = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) changed += pixel_difference(early, grown, x, y) > 60;
  EXPECT_GT(changed, 100) << "the tree grows during the first half";
}

TEST_F(AnimateCommand, GifAndWebmWithAnOrbit) {
  REQUIRE_FFMPEG_PROGRAMS();
  const std::string witness = std::string(RRRT_SCENES_DIR) + "/notch/notch-witness.path";
  for (const auto& [name, codec] : {std::pair<std::string, std::string>{"orbit.gif", "gif"}, {"orbit.webm", "vp9"}}) {
    const auto r = run_rrrt("render " + kNotch + " --path " + witness + " --animate " + file(name).string() +
                            " --fps 10 --duration 1 --orbit 90 --size 160x120 --supersample 1 --quiet");
    ASSERT_EQ(r.status, 0) << name << ": " << r.output;
    const auto info = probe(file(name));
    EXPECT_EQ(info.at("codec_name"), codec) << name;
    EXPECT_EQ(info.at("nb_read_frames"), "10") << name;
    EXPECT_EQ(info.at("width"), "160") << name;
  }
  // The orbit turns the camera: the first and last frames differ even where
  // no robot is (the obstacles seen from elsewhere).
  const Image first = decode_frame(file("orbit.webm"), 0, file("first.png"));
  const Image last = decode_frame(file("orbit.webm"), 9, file("last.png"));
  long long changed = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) changed += pixel_difference(first, last, x, y) > 60;
  EXPECT_GT(changed, 500);
}

TEST_F(AnimateCommand, BadOptionsExitTwoAndWriteNothing) {
  REQUIRE_VIDEOS();
  const std::string witness = std::string(RRRT_SCENES_DIR) + "/notch/notch-witness.path";
  const std::string base = "render " + kNotch + " --path " + witness;
  const std::string out = file("out.mp4").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {base + " --animate " + file("out.avi").string(), "must name a .mp4, .webm or .gif file"},
      {base + " --animate " + out + " --size 321x240", "needs an even width and height"},
      {base + " --animate " + out + " --fps 0", "--fps.*out of range"},
      {base + " --animate " + out + " --fps 1000", "--fps.*out of range"},
      {base + " --animate " + out + " --duration -1", "--duration"},
      {base + " --animate " + out + " --duration nan", "--duration"},
      {base + " --animate " + out + " --orbit abc", "--orbit"},
      {base + " --animate " + out + " --out " + file("x.png").string(), "--out and --animate"},
      {base + " --grow --out " + file("x.png").string(), "--grow is for videos"},
      {"render " + kNotch + " --animate " + out, "nothing moves"},
      {"render " + kNotch + " --animate " + out + " --grow", "nothing moves"},
      {base + " --animate /nonexistent/folder/out.mp4", "/nonexistent/folder"},
      {base + " --animate " + out + " --robot-at 0 0 0 0 0 0 2", "--robot-at"},
  };
  for (const auto& [args, pattern] : cases) {
    const auto r = run_rrrt(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(pattern))) << args << "\n"
                                                                  << r.output << "expected /" << pattern << "/";
    EXPECT_FALSE(fs::exists(out)) << args;
    EXPECT_FALSE(fs::exists(out + ".tmp")) << args;
  }
}

using rrrt::test::loaded_libraries;

TEST(AnimateModule, OnlyVideosAndVersionLoadFfmpeg) {
  REQUIRE_VIDEOS();
  EXPECT_EQ(loaded_libraries("check " + kNotch + " --start --goal --no-cache").find("libavcodec"), std::string::npos)
      << "rrrt check loaded FFmpeg";
  EXPECT_NE(loaded_libraries("--version").find("libavcodec"), std::string::npos)
      << "rrrt --version did not open the FFmpeg module";
}

}  // namespace

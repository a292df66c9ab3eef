// VideoEncoder: formats by extension, request checks, nothing half-written
// (an abandoned video leaves no file; a finished one no .tmp), and FFmpeg
// loaded only when the first video is opened.
#include "render/video_encoder.h"

#include "geometry/input_error.h"

#include <gtest/gtest.h>

#include "support/process_maps.h"
#include "support/scratch_dir.h"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;
using rrrt::render::Image;
using rrrt::render::VideoEncoder;
using rrrt::render::VideoFormat;
using rrrt::render::VideoRequest;

bool libavcodec_is_loaded() { return rrrt::test::library_is_mapped("libavcodec"); }

// Whether FFmpeg was mapped before any test ran (it must not be: see
// render/ffmpeg/ffmpeg_module.h).
bool libavcodec_loaded_at_start = true;
class RecordLoadedLibraries : public ::testing::Environment {
 public:
  void SetUp() override { libavcodec_loaded_at_start = libavcodec_is_loaded(); }
};
const auto* const record_loaded = ::testing::AddGlobalTestEnvironment(new RecordLoadedLibraries);

Image solid(int w, int h, std::uint8_t r) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = r;
    image.rgba[i + 3] = 255;
  }
  return image;
}

TEST(VideoFormat, ByExtension) {
  EXPECT_EQ(rrrt::render::video_format_for("a/b.MP4", "--animate"), VideoFormat::kMp4);
  EXPECT_EQ(rrrt::render::video_format_for("b.webm", "--animate"), VideoFormat::kWebm);
  EXPECT_EQ(rrrt::render::video_format_for("b.gif", "--animate"), VideoFormat::kGif);
  EXPECT_THROW(rrrt::render::video_format_for("b.avi", "--animate"), rrrt::InputError);
  EXPECT_THROW(rrrt::render::video_format_for("b", "--animate"), rrrt::InputError);
}

TEST(VideoRequest, Checked) {
  if (!rrrt::render::video_encoding_available()) {
    EXPECT_THROW(rrrt::render::validate_video_request({"x.mp4", VideoFormat::kMp4, 64, 48, 30}), rrrt::InputError);
    GTEST_SKIP() << "built without FFmpeg (RRRT_WITH_FFMPEG=OFF)";
  }
  EXPECT_NO_THROW(rrrt::render::validate_video_request({"x.mp4", VideoFormat::kMp4, 64, 48, 30}));
  EXPECT_NO_THROW(rrrt::render::validate_video_request({"x.gif", VideoFormat::kGif, 65, 47, 30}));
  EXPECT_THROW(rrrt::render::validate_video_request({"x.mp4", VideoFormat::kMp4, 65, 48, 30}), rrrt::InputError);
  EXPECT_THROW(rrrt::render::validate_video_request({"x.webm", VideoFormat::kWebm, 64, 47, 30}), rrrt::InputError);
  EXPECT_THROW(rrrt::render::validate_video_request({"x.mp4", VideoFormat::kMp4, 0, 48, 30}), rrrt::InputError);
  EXPECT_THROW(rrrt::render::validate_video_request({"x.mp4", VideoFormat::kMp4, 64, 48, 0}), rrrt::InputError);
  EXPECT_THROW(rrrt::render::validate_video_request({"x.mp4", VideoFormat::kMp4, 64, 48, 121}), rrrt::InputError);
}

TEST(VideoEncoder, NothingHalfWritten) {
  if (!rrrt::render::video_encoding_available()) GTEST_SKIP() << "built without FFmpeg (RRRT_WITH_FFMPEG=OFF)";
  rrrt::test::ScratchDir dir("rrrt_video_encoder");
  for (const auto& [name, format] : {std::pair<std::string, VideoFormat>{"v.mp4", VideoFormat::kMp4},
                                     {"v.webm", VideoFormat::kWebm},
                                     {"v.gif", VideoFormat::kGif}}) {
    const std::string file = (dir.path() / name).string();
    {
      VideoEncoder abandoned({file, format, 32, 24, 10});
      abandoned.add_frame(solid(32, 24, 10));
      EXPECT_TRUE(fs::exists(file + ".tmp")) << name;
      EXPECT_THROW(abandoned.add_frame(solid(30, 24, 10)), std::invalid_argument) << name;
    }
    EXPECT_FALSE(fs::exists(file)) << name;
    EXPECT_FALSE(fs::exists(file + ".tmp")) << name;

    VideoEncoder video({file, format, 32, 24, 10});
    for (int i = 0; i < 5; ++i) video.add_frame(solid(32, 24, static_cast<std::uint8_t>(40 * i)));
    EXPECT_EQ(video.frames(), 5);
    EXPECT_FALSE(fs::exists(file)) << name << ": not before finish()";
    video.finish();
    EXPECT_GT(fs::file_size(file), 0u) << name;
    EXPECT_FALSE(fs::exists(file + ".tmp")) << name;
  }
}

TEST(VideoEncoder, LoadsFfmpegOnlyWhenTheFirstVideoIsOpened) {
  EXPECT_FALSE(libavcodec_loaded_at_start) << "the process mapped libavcodec before any video was written";
  if (!rrrt::render::video_encoding_available()) GTEST_SKIP() << "built without FFmpeg (RRRT_WITH_FFMPEG=OFF)";
  rrrt::test::ScratchDir dir("rrrt_video_module");
  VideoEncoder video({(dir.path() / "v.gif").string(), VideoFormat::kGif, 8, 8, 10});
  EXPECT_TRUE(libavcodec_is_loaded());
}

TEST(VideoEncoder, UnwritableFolderIsAnInputError) {
  if (!rrrt::render::video_encoding_available()) GTEST_SKIP() << "built without FFmpeg (RRRT_WITH_FFMPEG=OFF)";
  EXPECT_THROW(VideoEncoder({"/nonexistent/folder/v.mp4", VideoFormat::kMp4, 32, 24, 10}), rrrt::InputError);
}

}  // namespace

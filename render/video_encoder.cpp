// The FFmpeg-free half of the video encoder: formats by extension, request
// checks, and VideoEncoder over the FFmpeg module, opened on first use (see
// render/ffmpeg/ffmpeg_module.h for why it is a module).
#include "render/video_encoder.h"

#include "geometry/input_error.h"
#include "geometry/module_path.h"
#include "render/camera.h"
#include "render/ffmpeg/ffmpeg_module.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace rrrt::render {

VideoFormat video_format_for(const std::string& path, const std::string& option) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".mp4") return VideoFormat::kMp4;
  if (ext == ".webm") return VideoFormat::kWebm;
  if (ext == ".gif") return VideoFormat::kGif;
  throw InputError(option + ": '" + path + "' must name a .mp4, .webm or .gif file");
}

void validate_video_request(const VideoRequest& request) {
  if (!video_encoding_available())
    throw InputError("this build leaves out video encoding (RRRT_WITH_FFMPEG=OFF): cannot write " + request.path);
  const std::string size = std::to_string(request.width) + "x" + std::to_string(request.height);
  if (request.width < 1 || request.height < 1 || request.width > max_image_size || request.height > max_image_size)
    throw InputError("--size: " + size + " is out of range for a video (expected 1 to " +
                     std::to_string(max_image_size) + " pixels each way)");
  if (request.format != VideoFormat::kGif && (request.width % 2 != 0 || request.height % 2 != 0))
    throw InputError("--size: " + size + ": " + video_format_name(request.format) +
                     " video (yuv420p) needs an even width and height");
  if (request.fps < 1 || request.fps > 120)
    throw InputError("--fps: " + std::to_string(request.fps) + " is out of range (expected 1 to 120)");
}

namespace {

const geometry::LoadedModule& module() {
  static const geometry::LoadedModule loaded =  // thread-safe, once
      geometry::load_module("RRRT_FFMPEG_MODULE", RRRT_FFMPEG_FILE_NAME, RRRT_FFMPEG_INSTALL_DIR,
                            {kFfmpegOpenEntryPoint, kFfmpegVersionEntryPoint},
                            "video: cannot load the FFmpeg encoder module (set RRRT_FFMPEG_MODULE to its path);");
  return loaded;
}

}  // namespace

bool video_encoding_available() { return RRRT_WITH_FFMPEG != 0; }

std::string video_library_version() {
  if (!video_encoding_available() || !module().loaded()) return "";
  std::string text;
  reinterpret_cast<FfmpegVersionEntryPoint>(module().symbols[1])(&text);
  return text;
}

struct VideoEncoder::Impl {
  std::unique_ptr<VideoWriter> writer;
};

VideoEncoder::VideoEncoder(const VideoRequest& request) : impl_(std::make_unique<Impl>()) {
  validate_video_request(request);
  if (!module().loaded()) throw std::runtime_error(module().error);
  impl_->writer.reset(reinterpret_cast<FfmpegOpenEntryPoint>(module().symbols[0])(&request));
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::add_frame(const Image& frame) { impl_->writer->add_frame(frame); }

int VideoEncoder::frames() const { return impl_->writer->frames(); }

void VideoEncoder::finish() { impl_->writer->finish(); }

}  // namespace rrrt::render

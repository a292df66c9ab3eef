// The FFmpeg-free half of the video encoder: formats by extension, request
// checks, and (RRRT_WITH_FFMPEG=OFF) an encoder that says it is left out.
#include "render/video_encoder.h"

#include "geometry/input_error.h"
#include "render/camera.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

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

std::string video_format_name(VideoFormat format) {
  switch (format) {
    case VideoFormat::kMp4: return "mp4";
    case VideoFormat::kWebm: return "webm";
    case VideoFormat::kGif: return "gif";
  }
  return "unknown";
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

#if !RRRT_WITH_FFMPEG

bool video_encoding_available() { return false; }

std::string video_library_version() { return ""; }

struct VideoEncoder::Impl {};

VideoEncoder::VideoEncoder(const VideoRequest& request) { validate_video_request(request); }
VideoEncoder::~VideoEncoder() = default;
void VideoEncoder::add_frame(const Image&) { throw std::logic_error("video encoding is left out of this build"); }
int VideoEncoder::frames() const { return 0; }
void VideoEncoder::finish() { throw std::logic_error("video encoding is left out of this build"); }

#endif

}  // namespace rrrt::render

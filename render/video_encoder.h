#pragma once
// Writing frames (Image) to a video file: MP4 (H.264), WebM (VP9) or an
// animated GIF. The interface names no FFmpeg type: only
// render/ffmpeg/video_encoder.cpp includes FFmpeg's libraries, and a build
// with RRRT_WITH_FFMPEG=OFF compiles it out (every encoder then throws,
// saying so).
#include "render/image.h"

#include <memory>
#include <string>

namespace rrrt::render {

/// The containers and codecs a video can be written in.
enum class VideoFormat {
  kMp4,   ///< .mp4: H.264 (libx264), yuv420p, constant quality; even width and height
  kWebm,  ///< .webm: VP9 (libvpx), yuv420p, constant quality; even width and height
  kGif,   ///< .gif: GIF, a fixed 256-colour palette, no dithering (flat figure colours stay flat)
};

/// The format a file name asks for, from its extension (case-insensitive:
/// .mp4, .webm, .gif). Throws InputError naming `option` and the file for
/// any other extension.
VideoFormat video_format_for(const std::string& path, const std::string& option);

/// "mp4", "webm" or "gif".
inline std::string video_format_name(VideoFormat format) {
  switch (format) {
    case VideoFormat::kMp4: return "mp4";
    case VideoFormat::kWebm: return "webm";
    case VideoFormat::kGif: return "gif";
  }
  return "unknown";
}

/// What to write. Frames come at a constant rate.
struct VideoRequest {
  std::string path;  ///< the file, written through path + ".tmp" renamed into place
  VideoFormat format = VideoFormat::kMp4;
  int width = 0;   ///< pixels, every frame's size
  int height = 0;  ///< pixels
  int fps = 30;    ///< frames per second, 1 to 120
};

/// Checks a request before any frame is drawn: a width and height of 1 to
/// 16384 (even for MP4 and WebM, whose yuv420p halves the chroma), fps 1 to
/// 120, and that this build can encode (RRRT_WITH_FFMPEG). Throws
/// InputError naming the value and what was expected.
void validate_video_request(const VideoRequest& request);

/// True when this build was made with FFmpeg's libraries (RRRT_WITH_FFMPEG).
bool video_encoding_available();

/// FFmpeg's version and libavcodec's, as linked ("5.1.9, libavcodec
/// 59.37.100"); "" without RRRT_WITH_FFMPEG (`rrrt --version` lists it).
std::string video_library_version();

/// One video being written. Frames are encoded as they come (memory does
/// not grow with the length); finish() flushes the encoder, writes the
/// trailer and renames the temporary file into place. Destroyed without
/// finish() (an exception, a cancelled run), it removes the temporary file:
/// nothing half-written is ever left under `request.path`.
class VideoEncoder {
 public:
  /// Opens the temporary file and the encoder. Throws InputError for a bad
  /// request (see validate_video_request) or a file that cannot be created,
  /// std::runtime_error when the codec cannot be opened.
  explicit VideoEncoder(const VideoRequest& request);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Encodes the next frame (RGBA, alpha ignored: frames are composited on
  /// their background already). Throws std::invalid_argument when its size
  /// is not the request's, std::runtime_error when encoding fails.
  void add_frame(const Image& frame);
  /// Frames added so far.
  int frames() const;
  /// Completes the file (see above). Throws std::runtime_error when writing
  /// fails (the temporary file is then removed).
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rrrt::render

#pragma once
// The seam between rrrt_render and its FFmpeg module. libavcodec brings in
// a hundred codec libraries, whose dynamic linking would cost every process
// start: so the encoder is built as a module of its own (rrrt_ffmpeg),
// opened with dlopen when the first video is written or FFmpeg's version is
// asked for. A run that writes no video never loads FFmpeg.
//
// Internal to render/ (not installed: the module is, its header is not).
#include "render/image.h"
#include "render/video_encoder.h"

#include <string>

namespace rrrt::render {

/// One open video file, as the module writes it (VideoEncoder's contract).
class VideoWriter {
 public:
  virtual ~VideoWriter() = default;
  virtual void add_frame(const Image& frame) = 0;
  virtual int frames() const = 0;
  virtual void finish() = 0;
};

/// Opens a writer for a checked request; throws what VideoEncoder's
/// constructor documents. The caller owns the result.
inline constexpr const char* kFfmpegOpenEntryPoint = "rrrt_ffmpeg_open_video";
using FfmpegOpenEntryPoint = VideoWriter* (*)(const VideoRequest* request);
/// video_library_version()'s text.
inline constexpr const char* kFfmpegVersionEntryPoint = "rrrt_ffmpeg_version";
using FfmpegVersionEntryPoint = void (*)(std::string* out);

}  // namespace rrrt::render

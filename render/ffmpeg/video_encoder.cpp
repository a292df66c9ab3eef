// The FFmpeg module's one translation unit, the only one that includes
// FFmpeg (render/ffmpeg/ffmpeg_module.h says why it is a module): videos over
// libavformat (the container), libavcodec (H.264, VP9, GIF) and libswscale
// (RGBA to yuv420p). Frames go straight to the encoder, so memory does not
// grow with the video's length.
#include "render/ffmpeg/ffmpeg_module.h"

#include "geometry/input_error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace rrrt::render {

namespace {

std::string av_error(int code) {
  std::array<char, AV_ERROR_MAX_STRING_SIZE> text{};
  av_strerror(code, text.data(), text.size());
  return text.data();
}

void check_av(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error("video: " + what + ": " + av_error(code));
}

/// The encoder for a format, the first of its candidates this FFmpeg has.
const AVCodec* find_encoder(VideoFormat format) {
  switch (format) {
    case VideoFormat::kMp4:
      if (const AVCodec* c = avcodec_find_encoder_by_name("libx264")) return c;
      return avcodec_find_encoder(AV_CODEC_ID_H264);
    case VideoFormat::kWebm:
      if (const AVCodec* c = avcodec_find_encoder_by_name("libvpx-vp9")) return c;
      return avcodec_find_encoder(AV_CODEC_ID_VP8);
    case VideoFormat::kGif: return avcodec_find_encoder(AV_CODEC_ID_GIF);
  }
  return nullptr;
}

/// GIF's fixed palette: a 6 x 6 x 6 colour cube (indices 0..215) and 40
/// greys between its levels (216..255), as 0xAARRGGBB.
std::array<std::uint32_t, 256> gif_palette() {
  std::array<std::uint32_t, 256> p{};
  for (int i = 0; i < 216; ++i) {
    const std::uint32_t r = 51u * static_cast<std::uint32_t>(i / 36), g = 51u * static_cast<std::uint32_t>(i / 6 % 6),
                        b = 51u * static_cast<std::uint32_t>(i % 6);
    p[static_cast<std::size_t>(i)] = 0xff000000u | (r << 16) | (g << 8) | b;
  }
  for (std::uint32_t k = 0; k < 40; ++k) {
    const std::uint32_t v = (k * 255u + 20u) / 40u;
    p[216 + k] = 0xff000000u | (v << 16) | (v << 8) | v;
  }
  return p;
}

/// The nearest palette entry: the nearest cube colour or the nearest grey,
/// whichever is closer.
std::uint8_t palette_index(const std::uint8_t* rgba, const std::array<std::uint32_t, 256>& palette) {
  auto level = [](int v) { return (v + 25) / 51; };
  const int r = rgba[0], g = rgba[1], b = rgba[2];
  const int cube = 36 * level(r) + 6 * level(g) + level(b);
  auto error = [&](std::size_t i) {
    const int pr = static_cast<int>(palette[i] >> 16 & 0xff), pg = static_cast<int>(palette[i] >> 8 & 0xff),
              pb = static_cast<int>(palette[i] & 0xff);
    return (r - pr) * (r - pr) + (g - pg) * (g - pg) + (b - pb) * (b - pb);
  };
  const int grey = 216 + std::clamp(((r + g + b) / 3 * 40) / 256, 0, 39);
  return static_cast<std::uint8_t>(
      error(static_cast<std::size_t>(grey)) < error(static_cast<std::size_t>(cube)) ? grey : cube);
}

}  // namespace

class FfmpegWriter final : public VideoWriter {
 public:
  explicit FfmpegWriter(const VideoRequest& request);
  ~FfmpegWriter() override;
  void add_frame(const Image& image) override;
  int frames() const override { return frame_count; }
  void finish() override;

 private:
  VideoRequest request;
  std::string temp;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  std::array<std::uint32_t, 256> palette = gif_palette();
  int frame_count = 0;
  bool finished = false;

  void release() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
      format = nullptr;
    }
    scaler = nullptr;
    if (!finished) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
    }
  }

  void open_codec();
  void open_file();
  void convert(const Image& image);
  void encode(const AVFrame* f);
};

void FfmpegWriter::open_codec() {
  const AVCodec* encoder = find_encoder(request.format);
  if (!encoder) throw std::runtime_error("video: this FFmpeg has no " + video_format_name(request.format) + " encoder");
  codec = avcodec_alloc_context3(encoder);
  if (!codec) throw std::runtime_error("video: cannot allocate the encoder");
  codec->width = request.width;
  codec->height = request.height;
  codec->time_base = AVRational{1, request.fps};
  codec->framerate = AVRational{request.fps, 1};
  codec->thread_count = 2;
  const bool gif = request.format == VideoFormat::kGif;
  codec->pix_fmt = gif ? AV_PIX_FMT_PAL8 : AV_PIX_FMT_YUV420P;
  if (!gif) {
    // Figures are sRGB; tagged BT.709 (limited range), the matrix the scaler converts with.
    codec->colorspace = AVCOL_SPC_BT709;
    codec->color_primaries = AVCOL_PRI_BT709;
    codec->color_trc = AVCOL_TRC_IEC61966_2_1;
    codec->color_range = AVCOL_RANGE_MPEG;
    codec->gop_size = request.fps;
  }
  if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  // Constant quality: figures are flat colours and thin lines, which a low
  // quantizer keeps sharp at a small bit rate.
  if (std::string(encoder->name) == "libx264") {
    av_dict_set(&options, "crf", "18", 0);
    av_dict_set(&options, "preset", "veryfast", 0);
  } else if (std::string(encoder->name) == "libvpx-vp9") {
    codec->bit_rate = 0;
    av_dict_set(&options, "crf", "31", 0);
    av_dict_set(&options, "deadline", "realtime", 0);
    av_dict_set(&options, "cpu-used", "8", 0);
  }
  const int opened = avcodec_open2(codec, encoder, &options);
  av_dict_free(&options);
  check_av(opened, "cannot open the " + std::string(encoder->name) + " encoder");

  frame = av_frame_alloc();
  packet = av_packet_alloc();
  if (!frame || !packet) throw std::runtime_error("video: cannot allocate a frame");
  frame->format = codec->pix_fmt;
  frame->width = request.width;
  frame->height = request.height;
  check_av(av_frame_get_buffer(frame, 0), "cannot allocate a frame");
  if (!gif) {
    scaler = sws_getContext(request.width, request.height, AV_PIX_FMT_RGBA, request.width, request.height,
                            AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr,
                            nullptr);
    if (!scaler) throw std::runtime_error("video: cannot set up the RGBA to yuv420p conversion");
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  }
}

void FfmpegWriter::open_file() {
  stream = avformat_new_stream(format, nullptr);
  if (!stream) throw std::runtime_error("video: cannot add a stream");
  check_av(avcodec_parameters_from_context(stream->codecpar, codec), "cannot describe the stream");
  stream->time_base = codec->time_base;
  const int opened = avio_open(&format->pb, temp.c_str(), AVIO_FLAG_WRITE);
  if (opened < 0) throw InputError(request.path + ": cannot write the video file (" + av_error(opened) + ")");
  check_av(avformat_write_header(format, nullptr), "cannot write the " + video_format_name(request.format) + " header");
}

void FfmpegWriter::convert(const Image& image) {
  if (scaler) {
    const std::uint8_t* source[1] = {image.rgba.data()};
    const int stride[1] = {image.width * 4};
    sws_scale(scaler, source, stride, 0, image.height, frame->data, frame->linesize);
    return;
  }
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* row = frame->data[0] + static_cast<std::ptrdiff_t>(y) * frame->linesize[0];
    for (int x = 0; x < image.width; ++x) row[x] = palette_index(image.pixel(x, y), palette);
  }
  std::copy(palette.begin(), palette.end(), reinterpret_cast<std::uint32_t*>(frame->data[1]));
}

void FfmpegWriter::encode(const AVFrame* f) {
  check_av(avcodec_send_frame(codec, f), "encoding failed");
  for (;;) {
    const int got = avcodec_receive_packet(codec, packet);
    if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
    check_av(got, "encoding failed");
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    const int written = av_interleaved_write_frame(format, packet);
    av_packet_unref(packet);
    check_av(written, "cannot write to " + temp);
  }
}

FfmpegWriter::FfmpegWriter(const VideoRequest& r) {
  // Errors come back as exceptions; the codecs' own statistics are noise.
  av_log_set_level(AV_LOG_ERROR);
  request = r;
  temp = r.path + ".tmp";
  const std::string muxer = video_format_name(r.format);
  try {
    check_av(avformat_alloc_output_context2(&format, nullptr, muxer.c_str(), temp.c_str()),
             "cannot set up the " + muxer + " container");
    open_codec();
    open_file();
  } catch (...) {
    release();
    throw;
  }
}

FfmpegWriter::~FfmpegWriter() { release(); }

void FfmpegWriter::add_frame(const Image& image) {
  if (image.width != request.width || image.height != request.height)
    throw std::invalid_argument("video: a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " frame for a " + std::to_string(request.width) + "x" + std::to_string(request.height) +
                                " video");
  if (finished) throw std::logic_error("video: add_frame after finish");
  check_av(av_frame_make_writable(frame), "cannot reuse the frame");
  convert(image);
  frame->pts = frame_count++;
  encode(frame);
}

void FfmpegWriter::finish() {
  if (finished) return;
  encode(nullptr);
  check_av(av_write_trailer(format), "cannot finish " + temp);
  check_av(avio_closep(&format->pb), "cannot close " + temp);
  std::error_code error;
  std::filesystem::rename(temp, request.path, error);
  if (error) throw InputError(request.path + ": cannot write the video file (" + error.message() + ")");
  finished = true;
}

}  // namespace rrrt::render

extern "C" rrrt::render::VideoWriter* rrrt_ffmpeg_open_video(const rrrt::render::VideoRequest* request) {
  return new rrrt::render::FfmpegWriter(*request);
}

extern "C" void rrrt_ffmpeg_version(std::string* out) {
  const unsigned v = avcodec_version();
  *out = std::string(av_version_info()) + ", libavcodec " + std::to_string(AV_VERSION_MAJOR(v)) + "." +
         std::to_string(AV_VERSION_MINOR(v)) + "." + std::to_string(AV_VERSION_MICRO(v));
}

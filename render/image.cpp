#include "render/image.h"

#include "geometry/input_error.h"

#include <png.h>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace rrrt::render {

namespace {
struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports through these instead of printing to stderr: the message
// goes into the InputError.
void on_png_error(png_structp png, png_const_charp message) {
  if (auto* out = static_cast<std::string*>(png_get_error_ptr(png))) *out = message ? message : "";
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}
}  // namespace

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0) throw InputError("cannot write an empty image", path);
  const std::string tmp = path + ".tmp";
  std::string message;
  bool opaque = true;
  for (std::size_t i = 3; i < image.rgba.size() && opaque; i += 4) opaque = image.rgba[i] == 255;
  volatile bool ok = false;
  {
    File file(std::fopen(tmp.c_str(), "wb"));
    if (!file) throw InputError("cannot open for writing", path);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (png && info && setjmp(png_jmpbuf(png)) == 0) {
      png_init_io(png, file.get());
      png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                   opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                   PNG_FILTER_TYPE_DEFAULT);
      png_write_info(png, info);
      // An opaque image is stored as RGB: a quarter smaller, same pixels.
      if (opaque) png_set_filler(png, 0, PNG_FILLER_AFTER);
      for (int y = 0; y < image.height; ++y) png_write_row(png, const_cast<png_bytep>(image.pixel(0, y)));
      png_write_end(png, nullptr);
      ok = std::fflush(file.get()) == 0;
    }
    png_destroy_write_struct(&png, &info);
  }
  std::error_code ec;
  if (ok) std::filesystem::rename(tmp, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError("failed to write PNG" + (message.empty() ? std::string() : " (" + message + ")"), path);
  }
}

Image read_png(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError("cannot open PNG", path);
  std::string message;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  Image image;
  volatile bool ok = false;
  if (png && info && setjmp(png_jmpbuf(png)) == 0) {
    png_init_io(png, file.get());
    png_read_info(png, info);
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    image = Image(static_cast<int>(png_get_image_width(png, info)), static_cast<int>(png_get_image_height(png, info)));
    for (int y = 0; y < image.height; ++y) png_read_row(png, image.pixel(0, y), nullptr);
    ok = true;
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) throw InputError("malformed PNG" + (message.empty() ? std::string() : " (" + message + ")"), path);
  return image;
}

}  // namespace rrrt::render

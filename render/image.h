#pragma once
// An RGBA8 image and PNG output.
#include <cstdint>
#include <string>
#include <vector>

namespace rrrt::render {

/// Row-major RGBA8 pixels, row 0 at the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0) {}
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4];
  }
  std::uint8_t* pixel(int x, int y) {
    return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4];
  }
};

/// Writes `image` as an 8-bit PNG: RGB when every pixel is opaque, else
/// RGBA (read_png gives back the same pixels either way). Atomic: written to a temporary file
/// and renamed, so a failure leaves no partial PNG. Throws InputError when the
/// file cannot be written.
void write_png(const Image& image, const std::string& path);

/// Reads an 8-bit PNG (any colour type libpng can expand to RGBA).
Image read_png(const std::string& path);

}  // namespace rrrt::render

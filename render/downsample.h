#pragma once
// Box-filter downsampling of supersampled pixels, in linear light.
#include <cstdint>

namespace rrrt::render {

/// Averages k x k blocks of premultiplied-alpha sRGB RGBA8 samples into
/// straight-alpha sRGB RGBA8 pixels.
///
/// Inputs: `src`, rows of `src_stride` bytes, row 0 the top; the block of
/// output pixel (x, y) is src pixels [x*k, x*k+k) x [y*k, y*k+k). Colours are
/// converted to linear light before averaging (averaging sRGB values would
/// darken antialiased edges), weighted by alpha, and converted back; alpha
/// is averaged. Output: `out_w` x `out_h` pixels written to `dst`, rows of
/// `dst_stride` bytes.
void downsample_box(const std::uint8_t* src, int src_stride, int k, int out_w, int out_h, std::uint8_t* dst,
                    int dst_stride);

}  // namespace rrrt::render

#include "render/downsample.h"

#include <array>
#include <cmath>

namespace rrrt::render {

namespace {

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double linear_to_srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

struct Tables {
  std::array<float, 256> to_linear{};
  // Linear -> sRGB8 by a fine table (4096 steps keeps every 8-bit level reachable).
  static constexpr int kSteps = 4096;
  std::array<std::uint8_t, kSteps + 1> to_srgb{};
  Tables() {
    for (int i = 0; i < 256; ++i)
      to_linear[static_cast<std::size_t>(i)] = static_cast<float>(srgb_to_linear(i / 255.0));
    for (int i = 0; i <= kSteps; ++i)
      to_srgb[static_cast<std::size_t>(i)] =
          static_cast<std::uint8_t>(std::lround(255.0 * linear_to_srgb(static_cast<double>(i) / kSteps)));
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

std::uint8_t encode(float linear) {
  const auto& t = tables();
  if (!(linear > 0.f)) return 0;
  if (linear >= 1.f) return 255;
  return t.to_srgb[static_cast<std::size_t>(std::lround(linear * Tables::kSteps))];
}

}  // namespace

void downsample_box(const std::uint8_t* src, int src_stride, int k, int out_w, int out_h, std::uint8_t* dst,
                    int dst_stride) {
  const auto& t = tables();
  const float inv_n = 1.f / static_cast<float>(k * k);
  for (int y = 0; y < out_h; ++y) {
    std::uint8_t* out = dst + static_cast<std::ptrdiff_t>(y) * dst_stride;
    for (int x = 0; x < out_w; ++x, out += 4) {
      float r = 0, g = 0, b = 0, a = 0;
      for (int sy = 0; sy < k; ++sy) {
        const std::uint8_t* s =
            src + static_cast<std::ptrdiff_t>(y * k + sy) * src_stride + static_cast<std::ptrdiff_t>(x) * k * 4;
        for (int sx = 0; sx < k; ++sx, s += 4) {
          if (s[3] == 0) continue;
          // Premultiplied sRGB -> straight -> linear, weighted by alpha.
          const float alpha = s[3] / 255.f;
          if (s[3] == 255) {
            r += t.to_linear[s[0]];
            g += t.to_linear[s[1]];
            b += t.to_linear[s[2]];
          } else {
            auto lin = [&](std::uint8_t c) {
              const float straight = std::fmin(1.f, (c / 255.f) / alpha);
              return static_cast<float>(srgb_to_linear(straight)) * alpha;
            };
            r += lin(s[0]);
            g += lin(s[1]);
            b += lin(s[2]);
          }
          a += alpha;
        }
      }
      if (a <= 0.f) {
        out[0] = out[1] = out[2] = out[3] = 0;
        continue;
      }
      out[0] = encode(r / a);
      out[1] = encode(g / a);
      out[2] = encode(b / a);
      out[3] = static_cast<std::uint8_t>(std::lround(std::fmin(1.f, a * inv_n) * 255.f));
    }
  }
}

}  // namespace rrrt::render

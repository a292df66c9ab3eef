#include "render/color.h"

#include <array>
#include <cmath>

namespace rrrt::render {

Color viridis(double t) {
  // Samples of matplotlib's viridis at t = 0, 1/8, ..., 1.
  static constexpr std::array<Color, 9> samples = {{
      {0.267f, 0.005f, 0.329f},
      {0.278f, 0.176f, 0.483f},
      {0.231f, 0.322f, 0.545f},
      {0.173f, 0.448f, 0.557f},
      {0.129f, 0.569f, 0.549f},
      {0.157f, 0.682f, 0.502f},
      {0.369f, 0.788f, 0.384f},
      {0.678f, 0.863f, 0.188f},
      {0.993f, 0.906f, 0.144f},
  }};
  if (!(t > 0.0)) return samples.front();  // also catches NaN
  if (t >= 1.0) return samples.back();
  const double x = t * 8.0;
  const auto i = static_cast<std::size_t>(std::floor(x));
  return samples[i].mix(samples[i + 1], static_cast<float>(x - static_cast<double>(i)));
}

}  // namespace rrrt::render

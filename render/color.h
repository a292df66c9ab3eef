#pragma once
// Colours of figures: straight (not premultiplied) RGBA in sRGB, 0..1.
#include <algorithm>

namespace rrrt::render {

/// A colour as sRGB components in [0, 1] with straight alpha (a = 1 opaque).
/// For meshes, a < 1 means translucent: drawn after everything opaque, with
/// depth writes off, so what lies behind shows through.
struct Color {
  float r = 0.f;
  float g = 0.f;
  float b = 0.f;
  float a = 1.f;

  constexpr Color() = default;
  constexpr Color(float r_, float g_, float b_, float a_ = 1.f) : r(r_), g(g_), b(b_), a(a_) {}
  constexpr Color with_alpha(float alpha) const { return {r, g, b, alpha}; }
  /// Linear blend in sRGB space: t = 0 gives *this, t = 1 gives `other`.
  Color mix(const Color& other, float t) const {
    t = std::clamp(t, 0.f, 1.f);
    return {r + (other.r - r) * t, g + (other.g - g) * t, b + (other.b - b) * t, a + (other.a - a) * t};
  }
};

/// The default figure palette: Okabe-Ito hues (readable by colour-blind
/// readers and in greyscale print), and a light neutral grey for obstacles.
namespace palette {
inline constexpr Color white{1.f, 1.f, 1.f};
inline constexpr Color black{0.f, 0.f, 0.f};
inline constexpr Color obstacle{0.74f, 0.76f, 0.80f};
inline constexpr Color outline{0.16f, 0.17f, 0.20f};
inline constexpr Color start{0.00f, 0.62f, 0.45f};            ///< bluish green
inline constexpr Color goal{0.84f, 0.37f, 0.00f};             ///< vermillion
inline constexpr Color path{0.00f, 0.45f, 0.70f};             ///< blue
inline constexpr Color ghost{0.34f, 0.71f, 0.91f};            ///< sky blue
inline constexpr Color tree_edge{0.35f, 0.35f, 0.38f};        ///< dark grey
inline constexpr Color tree_node{0.10f, 0.10f, 0.12f};        ///< near black
inline constexpr Color axis_x{0.86f, 0.15f, 0.12f};           ///< frame x: red
inline constexpr Color axis_y{0.13f, 0.63f, 0.17f};           ///< frame y: green
inline constexpr Color axis_z{0.12f, 0.30f, 0.85f};           ///< frame z: blue
inline constexpr Color tag_free{0.10f, 0.10f, 0.12f};         ///< free sample: near black
inline constexpr Color tag_contact{0.90f, 0.62f, 0.00f};      ///< contact q_c: orange
inline constexpr Color tag_retracted{0.80f, 0.47f, 0.65f};    ///< retracted q_d: reddish purple
inline constexpr Color tag_enhancement{0.00f, 0.45f, 0.70f};  ///< vertex enhancement: blue
inline constexpr Color tag_other{0.55f, 0.55f, 0.55f};        ///< any other tag: grey
}  // namespace palette

/// The viridis colour map (perceptually uniform, dark blue -> yellow) at t in
/// [0, 1] (clamped), piecewise linear between 9 samples of the map.
Color viridis(double t);

}  // namespace rrrt::render

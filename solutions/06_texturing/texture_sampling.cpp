// 06.3 — Wrap modes, nearest and bilinear sampling (reference solution).
#include <algorithm>
#include <cmath>

#include "contracts/texturing.h"

namespace gfxlab::texturing {

namespace {

/// A uv component as the sampling functions read it: NaN and infinities as 0.
double finite_or_zero(float c) {
  return std::isfinite(c) ? static_cast<double>(c) : 0.0;
}

/// a mod b in [0, b) for any finite a (b > 0).
double positive_mod(double a, double b) {
  const double r = std::fmod(a, b);
  return r < 0 ? r + b : r;
}

}  // namespace

int wrap_texel(double texel, int size, WrapMode mode) {
  if (size < 1 || std::isnan(texel)) return 0;
  const double n = size;
  switch (mode) {
    case WrapMode::ClampToEdge:
      return static_cast<int>(std::clamp(texel, 0.0, n - 1));
    case WrapMode::Repeat:
      if (!std::isfinite(texel)) return 0;
      return std::min(static_cast<int>(positive_mod(texel, n)), size - 1);
    case WrapMode::MirroredRepeat: {
      if (!std::isfinite(texel)) return 0;
      const double a = positive_mod(texel, 2 * n) - n;
      const double mirrored = a >= 0 ? a : -(1 + a);
      return std::clamp(static_cast<int>(n - 1 - mirrored), 0, size - 1);
    }
  }
  return 0;
}

Color sample_nearest(const Image& texture, glm::vec2 uv, WrapMode wrap) {
  const int w = texture.width(), h = texture.height();
  const int i = wrap_texel(std::floor(finite_or_zero(uv.x) * w), w, wrap);
  const int j = wrap_texel(std::floor(finite_or_zero(uv.y) * h), h, wrap);
  return texture.at(i, j);
}

Color sample_bilinear(const Image& texture, glm::vec2 uv, WrapMode wrap) {
  const int w = texture.width(), h = texture.height();
  const double u = finite_or_zero(uv.x) * w - 0.5, v = finite_or_zero(uv.y) * h - 0.5;
  const double i0 = std::floor(u), j0 = std::floor(v);
  const auto alpha = static_cast<float>(u - i0), beta = static_cast<float>(v - j0);
  const int x0 = wrap_texel(i0, w, wrap), x1 = wrap_texel(i0 + 1, w, wrap);
  const int y0 = wrap_texel(j0, h, wrap), y1 = wrap_texel(j0 + 1, h, wrap);
  return (1 - alpha) * (1 - beta) * texture.at(x0, y0) + alpha * (1 - beta) * texture.at(x1, y0) +
         (1 - alpha) * beta * texture.at(x0, y1) + alpha * beta * texture.at(x1, y1);
}

}  // namespace gfxlab::texturing

// 06.5 — Level selection from screen-space derivatives (GL's rho and lambda) and trilinear filtering
// (reference solution).
#include <algorithm>
#include <cmath>

#include "contracts/texturing.h"

namespace gfxlab::texturing {

float level_of_detail(float dudx, float dvdx, float dudy, float dvdy, int width, int height, int levels) {
  const double top = std::max(levels - 1, 0);
  const double w = width, h = height;
  const double along_x = std::hypot(w * dudx, h * dvdx), along_y = std::hypot(w * dudy, h * dvdy);
  const double rho = std::max(along_x, along_y);
  if (std::isnan(rho)) return 0.0f;      // NaN derivatives: the base level
  if (!(rho > 0)) return 0.0f;           // lambda = log2(0) = -infinity: the base level
  const double lambda = std::log2(rho);  // +infinity for an infinite rho
  return static_cast<float>(std::clamp(lambda, 0.0, top));
}

Color sample_trilinear(const std::vector<Image>& pyramid, glm::vec2 uv, float lambda, WrapMode wrap) {
  if (pyramid.empty()) return Color(0, 0, 0, 1);
  const auto top = static_cast<float>(pyramid.size() - 1);
  const float d = std::isnan(lambda) ? 0.0f : std::clamp(lambda, 0.0f, top);
  const auto lower = static_cast<std::size_t>(std::floor(d));
  const std::size_t upper = std::min(lower + 1, pyramid.size() - 1);
  const float f = d - static_cast<float>(lower);
  const Color a = sample_bilinear(pyramid[lower], uv, wrap);
  if (f == 0 || upper == lower) return a;
  return (1 - f) * a + f * sample_bilinear(pyramid[upper], uv, wrap);
}

}  // namespace gfxlab::texturing

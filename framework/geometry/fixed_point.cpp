#include "geometry/fixed_point.h"

#include <cmath>

#include <glm/vec2.hpp>

namespace gfxlab {

namespace {

/// Round to nearest, ties away from zero (Mesa's util_iround).
std::int64_t round_half_away(float f) {
  return f >= 0.0f ? static_cast<std::int64_t>(f + 0.5f) : static_cast<std::int64_t>(f - 0.5f);
}

}  // namespace

FixedPoint to_fixed(glm::vec2 window) {
  const float scale = static_cast<float>(kFixedOne);
  return {round_half_away((window.x - 0.5f) * scale), round_half_away((window.y - 0.5f) * scale)};
}

glm::dvec2 to_window(FixedPoint p) {
  const double scale = static_cast<double>(kFixedOne);
  return {static_cast<double>(p.x) / scale + 0.5, static_cast<double>(p.y) / scale + 0.5};
}

float snap_to_subpixel_grid(float v) {
  const float scale = static_cast<float>(kFixedOne);
  return std::nearbyint(v * scale) / scale;
}

}  // namespace gfxlab

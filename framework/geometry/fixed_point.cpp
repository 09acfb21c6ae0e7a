#include "geometry/fixed_point.h"

#include <cmath>

#include <glm/vec2.hpp>

namespace gfxlab {

namespace {

/// Round to nearest, ties to even: llvmpipe snaps with SSE's cvtps2dq (_mm_cvtps_epi32) in the
/// default rounding mode, not with util_iround (checked: TrianglesGlMatch.OffGridCornersSnapAsLlvmpipe).
std::int64_t round_half_even(float f) {
  return static_cast<std::int64_t>(std::nearbyint(f));
}

}  // namespace

FixedPoint to_fixed(glm::vec2 window) {
  const float scale = static_cast<float>(kFixedOne);
  return {round_half_even((window.x - 0.5f) * scale), round_half_even((window.y - 0.5f) * scale)};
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

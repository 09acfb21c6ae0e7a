// 06.5 — Level selection from screen-space derivatives (GL's rho and lambda) and trilinear filtering.
// Contract: framework/modules/texturing.h.
#include <algorithm>
#include <cmath>

#include "modules/texturing.h"

namespace gfxlab::texturing {

float level_of_detail(float dudx, float dvdx, float dudy, float dvdy, int width, int height, int levels) {
  // TODO(06.5): rho = max of the two scaled derivative lengths, lambda = log2(rho), clamped to
  // [0, levels - 1]; rho = 0 and NaN give 0, an infinite rho levels - 1.
  (void)dudx, (void)dvdx, (void)dudy, (void)dvdy, (void)width, (void)height, (void)levels;
  return 0.0f;
}

Color sample_trilinear(const std::vector<Image>& pyramid, glm::vec2 uv, float lambda, WrapMode wrap) {
  // TODO(06.5): mix the bilinear samples of levels floor(lambda) and the next by the fraction of lambda
  // (clamped to the pyramid; NaN as 0). An empty pyramid gives opaque black.
  (void)pyramid, (void)uv, (void)lambda, (void)wrap;
  return Color(1, 0, 1, 1);
}

}  // namespace gfxlab::texturing

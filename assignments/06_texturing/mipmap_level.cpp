// 06.5 — Level selection from screen-space derivatives (GL's rho and lambda) and trilinear filtering.
// Contract: framework/contracts/texturing.h.
#include <algorithm>
#include <cmath>

#include "contracts/texturing.h"

namespace gfxlab::texturing {

float level_of_detail(float dudx, float dvdx, float dudy, float dvdy, int width, int height, int levels) {
  // TODO(06.5): GL's rho and lambda, as contracts/texturing.h says for level_of_detail.
  (void)dudx, (void)dvdx, (void)dudy, (void)dvdy, (void)width, (void)height, (void)levels;
  return 0.0f;
}

Color sample_trilinear(const std::vector<Image>& pyramid, glm::vec2 uv, float lambda, WrapMode wrap) {
  // TODO(06.5): two levels' bilinear samples mixed, as contracts/texturing.h says for sample_trilinear.
  (void)pyramid, (void)uv, (void)lambda, (void)wrap;
  return Color(1, 0, 1, 1);
}

}  // namespace gfxlab::texturing

// 06.3 — Wrap modes, nearest and bilinear sampling. Contract: framework/contracts/texturing.h.
#include <algorithm>
#include <cmath>

#include "contracts/texturing.h"

namespace gfxlab::texturing {

int wrap_texel(double texel, int size, WrapMode mode) {
  // TODO(06.3): the wrap modes in double with std::fmod, as contracts/texturing.h says for wrap_texel.
  (void)texel, (void)size, (void)mode;
  return 0;
}

Color sample_nearest(const Image& texture, glm::vec2 uv, WrapMode wrap) {
  // TODO(06.3): nearest sampling, as contracts/texturing.h says for sample_nearest.
  (void)texture, (void)uv, (void)wrap;
  return Color(1, 0, 1, 1);  // magenta: not sampled yet
}

Color sample_bilinear(const Image& texture, glm::vec2 uv, WrapMode wrap) {
  // TODO(06.3): bilinear sampling, as contracts/texturing.h says for sample_bilinear.
  (void)texture, (void)uv, (void)wrap;
  return Color(1, 0, 1, 1);
}

}  // namespace gfxlab::texturing

// 06.3 — Wrap modes, nearest and bilinear sampling. Contract: framework/modules/texturing.h.
#include <algorithm>
#include <cmath>

#include "modules/texturing.h"

namespace gfxlab::texturing {

int wrap_texel(double texel, int size, WrapMode mode) {
  // TODO(06.3): repeat, clamp_to_edge and mirrored_repeat on an integer texel coordinate (GL spec table
  // 8.20). Use std::fmod on the double (never convert a huge texel to int first); NaN gives 0.
  (void)texel, (void)size, (void)mode;
  return 0;
}

Color sample_nearest(const Image& texture, glm::vec2 uv, WrapMode wrap) {
  // TODO(06.3): the texel (wrap(floor(u W)), wrap(floor(v H))); a NaN or infinite component is read as 0.
  (void)texture, (void)uv, (void)wrap;
  return Color(1, 0, 1, 1);  // magenta: not sampled yet
}

Color sample_bilinear(const Image& texture, glm::vec2 uv, WrapMode wrap) {
  // TODO(06.3): u' = u W - 1/2, i0 = floor(u'), alpha = u' - i0 (likewise v); mix the four wrapped texels.
  (void)texture, (void)uv, (void)wrap;
  return Color(1, 0, 1, 1);
}

}  // namespace gfxlab::texturing

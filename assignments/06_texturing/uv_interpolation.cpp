// 06.2 — Perspective-correct texture coordinates, and the screen-space version that shows the
// distortion. Contract: framework/contracts/texturing.h.
#include "contracts/texturing.h"

namespace gfxlab::texturing {

glm::vec4 interpolate_attribute(glm::dvec3 screen_weights, glm::dvec3 inv_w,
                                const std::array<glm::vec4, 3>& corner,
                                barycentrics::Interpolation interpolation) {
  // TODO(06.2): perspective-correct or screen-space weights, then interpolate (contracts/texturing.h).
  (void)screen_weights, (void)inv_w, (void)interpolation;
  return corner[0];
}

}  // namespace gfxlab::texturing

// 06.2 — Perspective-correct texture coordinates, and the screen-space version that shows the
// distortion (reference solution).
#include "contracts/texturing.h"

namespace gfxlab::texturing {

glm::vec4 interpolate_attribute(glm::dvec3 screen_weights, glm::dvec3 inv_w,
                                const std::array<glm::vec4, 3>& corner,
                                barycentrics::Interpolation interpolation) {
  const glm::dvec3 weights = interpolation == barycentrics::Interpolation::Perspective
                                 ? barycentrics::perspective_correct(screen_weights, inv_w)  // 03.3
                                 : screen_weights;
  return barycentrics::interpolate(weights, corner[0], corner[1], corner[2]);  // 03.2
}

}  // namespace gfxlab::texturing

// 06.1 — Texture coordinates from an object-space position: planar, cylindrical and spherical
// projections, and the atlas case. Contract: framework/modules/texturing.h.
#include <algorithm>
#include <cmath>

#include "modules/texturing.h"

namespace gfxlab::texturing {

// Helpers you add go in an anonymous namespace here, e.g. the longitude u that two projections share.

glm::vec2 planar_uv(glm::vec3 object_position) {
  // TODO(06.1): project along z onto the xy plane: u = x + 1/2, v = y + 1/2.
  (void)object_position;
  return {0.0f, 0.0f};
}

glm::vec2 cylindrical_uv(glm::vec3 object_position) {
  // TODO(06.1): u = longitude / 2 pi in [0, 1) (0 on +x, growing towards -z; atan2(-z, x)), v = y + 1/2.
  // Points on the axis get u = 0.
  (void)object_position;
  return {0.0f, 0.0f};
}

glm::vec2 spherical_uv(glm::vec3 object_position) {
  // TODO(06.1): u as cylindrical_uv, v = asin(y / |p|) / pi + 1/2; the origin gets (0, 1/2).
  (void)object_position;
  return {0.0f, 0.0f};
}

glm::vec2 atlas_uv(glm::vec2 face_uv, int cell, int columns, int rows) {
  // TODO(06.1): move the clamped face uv into cell `cell` of a columns x rows atlas (cell 0 bottom-left,
  // numbered along rows; cells past the last wrap around).
  (void)cell, (void)columns, (void)rows;
  return face_uv;
}

}  // namespace gfxlab::texturing

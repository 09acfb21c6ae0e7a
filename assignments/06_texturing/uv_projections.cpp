// 06.1 — Texture coordinates from an object-space position: planar, cylindrical and spherical
// projections, and the atlas case. Contract: framework/contracts/texturing.h.
#include <algorithm>
#include <cmath>

#include "contracts/texturing.h"

namespace gfxlab::texturing {

// Helpers you add go in an anonymous namespace here, e.g. the longitude u that two projections share.

glm::vec2 planar_uv(glm::vec3 object_position) {
  // TODO(06.1): planar projection along z, as contracts/texturing.h says for planar_uv.
  (void)object_position;
  return {0.0f, 0.0f};
}

glm::vec2 cylindrical_uv(glm::vec3 object_position) {
  // TODO(06.1): cylindrical projection about y (atan2(-z, x)), as contracts/texturing.h says.
  (void)object_position;
  return {0.0f, 0.0f};
}

glm::vec2 spherical_uv(glm::vec3 object_position) {
  // TODO(06.1): spherical projection about the origin, as contracts/texturing.h says for spherical_uv.
  (void)object_position;
  return {0.0f, 0.0f};
}

glm::vec2 atlas_uv(glm::vec2 face_uv, int cell, int columns, int rows) {
  // TODO(06.1): the face uv moved into its atlas cell, as contracts/texturing.h says for atlas_uv.
  (void)cell, (void)columns, (void)rows;
  return face_uv;
}

}  // namespace gfxlab::texturing

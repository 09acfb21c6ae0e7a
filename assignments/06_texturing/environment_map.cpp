// 06.6 — Environment mapping: the reflection vector and the cube map lookup. Contract:
// framework/modules/texturing.h.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "modules/texturing.h"

namespace gfxlab::texturing {

glm::vec3 reflect_direction(glm::vec3 incident, glm::vec3 normal) {
  // TODO(06.6): R = I - 2 (N . I) N with N the normalised normal; a zero normal gives I back.
  (void)normal;
  return incident;
}

CubeCoordinate cube_coordinate(glm::vec3 direction) {
  // TODO(06.6): the major axis (ties: x, then y, then z) picks the face; (sc, tc, ma) from the GL spec's
  // table 8.19 give s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2.
  (void)direction;
  return {};
}

Color sample_cube(const std::array<Image, 6>& faces, glm::vec3 direction) {
  // TODO(06.6): cube_coordinate, then sample_bilinear with clamp_to_edge on that face.
  (void)faces, (void)direction;
  return Color(0, 0, 0, 1);
}

}  // namespace gfxlab::texturing

// 06.6 — Environment mapping: the reflection vector and the cube map lookup. Contract:
// framework/contracts/texturing.h.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/texturing.h"

namespace gfxlab::texturing {

glm::vec3 reflect_direction(glm::vec3 incident, glm::vec3 normal) {
  // TODO(06.6): the mirror direction, as contracts/texturing.h says for reflect_direction.
  (void)normal;
  return incident;
}

CubeCoordinate cube_coordinate(glm::vec3 direction) {
  // TODO(06.6): the face and (s, t) of table 8.19, as contracts/texturing.h says for cube_coordinate.
  (void)direction;
  return {};
}

Color sample_cube(const std::array<Image, 6>& faces, glm::vec3 direction) {
  // TODO(06.6): cube_coordinate, then bilinear on that face, as contracts/texturing.h says.
  (void)faces, (void)direction;
  return Color(0, 0, 0, 1);
}

}  // namespace gfxlab::texturing

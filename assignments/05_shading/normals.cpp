// 05.5 — Normals for the three shading modes: the normal matrix (the inverse transpose of the
// model's upper 3x3) and the face normal of flat shading. Your code goes here; see
// framework/contracts/shading.h for the contract.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "contracts/shading.h"

namespace gfxlab::shading {

glm::mat3 normal_matrix(const glm::mat4& model) {
  // TODO(05.5): the normal matrix (contracts/shading.h); the upper-3x3 placeholder fails non-uniform scale.
  return glm::mat3(model);
}

glm::vec3 face_normal(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  // TODO(05.5): the unit face normal, as contracts/shading.h says for face_normal.
  (void)a, (void)b, (void)c;
  return glm::vec3(0.0f);
}

}  // namespace gfxlab::shading

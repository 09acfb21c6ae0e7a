// 05.5 — Normals for the three shading modes: the normal matrix (the inverse transpose of the
// model's upper 3x3) and the face normal of flat shading. Your code goes here; see
// framework/modules/shading.h for the contract.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "modules/shading.h"

namespace gfxlab::shading {

glm::mat3 normal_matrix(const glm::mat4& model) {
  // TODO(05.5): the inverse transpose of the upper 3x3 of `model`; the zero matrix when its
  // determinant is 0 or not finite. The placeholder (the upper 3x3 itself) is wrong under
  // non-uniform scale.
  return glm::mat3(model);
}

glm::vec3 face_normal(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  // TODO(05.5): safe_normalize(cross(b - a, c - a)); zero for a degenerate triangle.
  (void)a, (void)b, (void)c;
  return glm::vec3(0.0f);
}

}  // namespace gfxlab::shading

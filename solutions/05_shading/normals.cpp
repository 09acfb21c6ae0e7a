// 05.5 — Normals for the three shading modes: the normal matrix (the inverse transpose of the
// model's upper 3x3) and the face normal of flat shading. See framework/contracts/shading.h.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "contracts/shading.h"

namespace gfxlab::shading {

glm::mat3 normal_matrix(const glm::mat4& model) {
  const glm::mat3 upper(model);
  const float det = glm::determinant(upper);
  if (det == 0.0f || !std::isfinite(det)) return glm::mat3(0.0f);
  return glm::transpose(glm::inverse(upper));
}

glm::vec3 face_normal(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  return safe_normalize(glm::cross(b - a, c - a));
}

}  // namespace gfxlab::shading

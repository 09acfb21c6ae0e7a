// 08.4 — Quaternion slerp along the shortest path, with normalised lerp for nearly parallel keys.
// See framework/contracts/keyframing.h.
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/keyframing.h"

namespace gfxlab::keyframing {

glm::vec4 normalize_quaternion(glm::vec4 q) {
  const float len2 = glm::dot(q, q);
  if (!(len2 > kMinQuaternionLength2) || !std::isfinite(len2)) return {0, 0, 0, 1};
  return q / std::sqrt(len2);
}

glm::vec4 slerp(glm::vec4 a, glm::vec4 b, float u) {
  float cos_theta = glm::dot(a, b);
  if (cos_theta < 0.0f) {  // q and -q are one rotation: take the shorter way
    b = -b;
    cos_theta = -cos_theta;
  }
  if (cos_theta > kSlerpDotThreshold) return normalize_quaternion((1.0f - u) * a + u * b);
  const float theta = std::acos(cos_theta);
  const float sin_theta = std::sin(theta);
  return normalize_quaternion((std::sin((1.0f - u) * theta) * a + std::sin(u * theta) * b) / sin_theta);
}

}  // namespace gfxlab::keyframing

// 08.2, 08.3, 08.5 — Step, linear, cubic Hermite (glTF's CUBICSPLINE), Catmull-Rom (uniform and
// centripetal) and ease-in/out. See framework/contracts/keyframing.h.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/keyframing.h"

namespace gfxlab::keyframing {

glm::vec4 interpolate_step(glm::vec4 a, glm::vec4 b, float u) {
  return u < 1.0f ? a : b;
}

glm::vec4 interpolate_linear(glm::vec4 a, glm::vec4 b, float u) {
  return (1.0f - u) * a + u * b;
}

glm::vec4 hermite(glm::vec4 p0, glm::vec4 m0, glm::vec4 p1, glm::vec4 m1, float u) {
  const float u2 = u * u, u3 = u2 * u;
  const float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u;
  const float h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  return h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
}

glm::vec4 cubic_spline(glm::vec4 p0, glm::vec4 out_tangent0, glm::vec4 p1, glm::vec4 in_tangent1, float dt,
                       float u) {
  return hermite(p0, dt * out_tangent0, p1, dt * in_tangent1, u);
}

glm::vec4 catmull_rom(glm::vec4 p0, glm::vec4 p1, glm::vec4 p2, glm::vec4 p3, float u, float alpha) {
  float d1 = std::pow(glm::length(p2 - p1), alpha);
  if (!(d1 > 0.0f)) return p1;  // p1 == p2: the segment is a point
  float d0 = std::pow(glm::length(p1 - p0), alpha);
  float d2 = std::pow(glm::length(p3 - p2), alpha);
  if (!(d0 > 0.0f)) d0 = d1;
  if (!(d2 > 0.0f)) d2 = d1;
  const glm::vec4 m1 = d1 * ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1);
  const glm::vec4 m2 = d1 * ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2);
  return hermite(p1, m1, p2, m2, u);
}

float ease_in_out(float u) {
  const float x = std::clamp(u, 0.0f, 1.0f);
  return x * x * (3.0f - 2.0f * x);
}

}  // namespace gfxlab::keyframing

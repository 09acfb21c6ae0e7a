// 08.2, 08.3, 08.5 — Step, linear, cubic Hermite (glTF's CUBICSPLINE), Catmull-Rom (uniform and
// centripetal) and ease-in/out. Your code goes here; see framework/contracts/keyframing.h.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/keyframing.h"

namespace gfxlab::keyframing {

glm::vec4 interpolate_step(glm::vec4 a, glm::vec4 b, float u) {
  // TODO(08.2): STEP, as contracts/keyframing.h says for interpolate_step; the placeholder gives a.
  (void)b, (void)u;
  return a;
}

glm::vec4 interpolate_linear(glm::vec4 a, glm::vec4 b, float u) {
  // TODO(08.2): LINEAR, (1 - u) a + u b. The placeholder always gives a.
  (void)b, (void)u;
  return a;
}

glm::vec4 hermite(glm::vec4 p0, glm::vec4 m0, glm::vec4 p1, glm::vec4 m1, float u) {
  // TODO(08.3): the four Hermite basis functions of u times p0, m0, p1, m1. The placeholder gives p0.
  (void)m0, (void)p1, (void)m1, (void)u;
  return p0;
}

glm::vec4 cubic_spline(glm::vec4 p0, glm::vec4 out_tangent0, glm::vec4 p1, glm::vec4 in_tangent1, float dt,
                       float u) {
  // TODO(08.3): hermite with the tangents scaled by the interval length dt (glTF 2.0, Appendix C).
  (void)out_tangent0, (void)p1, (void)in_tangent1, (void)dt, (void)u;
  return p0;
}

glm::vec4 catmull_rom(glm::vec4 p0, glm::vec4 p1, glm::vec4 p2, glm::vec4 p3, float u, float alpha) {
  // TODO(08.3): Catmull-Rom as a Hermite segment (contracts/keyframing.h); the placeholder gives p1.
  (void)p0, (void)p2, (void)p3, (void)u, (void)alpha;
  return p1;
}

float ease_in_out(float u) {
  // TODO(08.5): the smoothstep of u, as contracts/keyframing.h says. The placeholder leaves u as it is.
  return u;
}

}  // namespace gfxlab::keyframing

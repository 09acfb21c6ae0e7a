// 08.4 — Quaternion slerp along the shortest path, with normalised lerp for nearly parallel keys.
// Your code goes here; see framework/modules/keyframing.h.
#include <cmath>

#include <glm/geometric.hpp>

#include "modules/keyframing.h"

namespace gfxlab::keyframing {

glm::vec4 normalize_quaternion(glm::vec4 q) {
  // TODO(08.4): q / |q|; the identity (0, 0, 0, 1) for dot(q, q) <= kMinQuaternionLength2 or a
  // non-finite q. The placeholder returns q unchanged.
  return q;
}

glm::vec4 slerp(glm::vec4 a, glm::vec4 b, float u) {
  // TODO(08.4): flip b when dot(a, b) < 0; normalised lerp above kSlerpDotThreshold; otherwise
  // (sin((1 - u) theta) a + sin(u theta) b) / sin theta; normalise. The placeholder gives a.
  (void)b, (void)u;
  return a;
}

}  // namespace gfxlab::keyframing

// 08.4 — Quaternion slerp along the shortest path, with normalised lerp for nearly parallel keys.
// Your code goes here; see framework/contracts/keyframing.h.
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/keyframing.h"

namespace gfxlab::keyframing {

glm::vec4 normalize_quaternion(glm::vec4 q) {
  // TODO(08.4): q / |q|, as contracts/keyframing.h says for normalize_quaternion; placeholder: q.
  return q;
}

glm::vec4 slerp(glm::vec4 a, glm::vec4 b, float u) {
  // TODO(08.4): slerp along the shortest path, as contracts/keyframing.h says; the placeholder gives a.
  (void)b, (void)u;
  return a;
}

}  // namespace gfxlab::keyframing

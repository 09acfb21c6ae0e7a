// The helpers contracts/shading.h gives the student, defined by the framework. Student code may call
// what this file defines; it may call nothing else of the module's (cmake/StudentSymbols.cmake).
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/shading.h"

namespace gfxlab::shading {

glm::vec3 safe_normalize(glm::vec3 v) {
  const float len2 = glm::dot(v, v);
  if (!(len2 > 1e-30f) || !(len2 < 3.0e38f)) return glm::vec3(0.0f);
  return v / std::sqrt(len2);
}

}  // namespace gfxlab::shading

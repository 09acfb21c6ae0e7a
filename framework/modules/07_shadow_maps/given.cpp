// The helpers contracts/shadow_maps.h gives the student, defined by the framework. Student code may
// call what this file defines; it may call nothing else of the module's (cmake/StudentSymbols.cmake).
#include <cmath>

#include "contracts/shadow_maps.h"

namespace gfxlab::shadow_maps {

glm::vec3 light_up(glm::vec3 direction) {
  return std::abs(direction.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
}

}  // namespace gfxlab::shadow_maps

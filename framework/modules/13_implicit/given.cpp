// What contracts/implicit.h gives the student, defined by the framework: twisted() and
// displacement(). Student code may call what this file defines; it may call nothing else of the
// module's (cmake/StudentSymbols.cmake).
#include <cmath>

#include "contracts/implicit.h"

namespace gfxlab::implicit {

Vec3 twisted(const Vec3& p, double rate) {
  const double angle = rate * p.y, c = std::cos(angle), s = std::sin(angle);
  return Vec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z);
}

double displacement(const Vec3& p, double amplitude, double frequency) {
  return amplitude * std::sin(frequency * p.x) * std::sin(frequency * p.y) * std::sin(frequency * p.z);
}

}  // namespace gfxlab::implicit

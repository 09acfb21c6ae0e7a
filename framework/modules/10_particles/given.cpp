// The helpers contracts/particles.h gives the student, defined by the framework. Student code may
// call what this file defines; it may call nothing else of the module's (cmake/StudentSymbols.cmake).
#include "contracts/particles.h"

namespace gfxlab::particles {

std::vector<int> cloth_triangles(int columns, int rows) {
  std::vector<int> out;
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < columns; ++c) {
      const int i = r * columns + c;
      out.insert(out.end(), {i, i + 1, i + columns + 1, i, i + columns + 1, i + columns});
    }
  return out;
}

}  // namespace gfxlab::particles

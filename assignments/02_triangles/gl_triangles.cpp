// 02.5 — The GL version. Your code goes here; see framework/contracts/triangles.h for the contract.
#include <glad/gl.h>

#include "contracts/triangles.h"

namespace gfxlab::triangles {

void draw_triangles_gl(const std::vector<glm::vec2>& positions, const std::vector<Color>& colors,
                       const std::vector<std::uint32_t>& indices) {
  // TODO(02.5): vertex array, position/colour/element buffers, glDrawElements (contracts/triangles.h).
  (void)positions, (void)colors, (void)indices;
}

}  // namespace gfxlab::triangles

// 02.5 — The GL version. Your code goes here; see framework/modules/triangles.h for the contract.
#include <glad/gl.h>

#include "modules/triangles.h"

namespace gfxlab::triangles {

void draw_triangles_gl(const std::vector<glm::vec2>& positions, const std::vector<Color>& colors,
                       const std::vector<std::uint32_t>& indices) {
  // TODO(02.5): create a vertex array object, a buffer for the positions (attribute 0, 2 floats),
  // one for the colours (attribute 1, 4 floats) and an element buffer for the indices; describe the
  // attributes with glVertexAttribPointer; draw with glDrawElements(GL_TRIANGLES, ...,
  // GL_UNSIGNED_INT, ...); unbind and delete what you created.
  (void)positions, (void)colors, (void)indices;
}

}  // namespace gfxlab::triangles

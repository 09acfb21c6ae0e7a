// 03.5 — The GL version. Your code goes here; see framework/modules/barycentrics.h for the contract.
#include <glad/gl.h>

#include <cstddef>

#include "modules/barycentrics.h"

namespace gfxlab::barycentrics {

void draw_clip_triangles_gl(const std::vector<ClipVertex>& vertices) {
  // TODO(03.5): create a vertex array object and one vertex buffer, upload `vertices` as they are
  // (glBufferData with sizeof(ClipVertex) per vertex), describe attribute 0 (vec4 position),
  // 1 (vec4 color) and 2 (vec2 uv) with glVertexAttribPointer, stride sizeof(ClipVertex) and
  // offsetof(ClipVertex, member), draw with glDrawArrays(GL_TRIANGLES, ...), then delete the
  // buffer and the vertex array.
  (void)vertices;
}

}  // namespace gfxlab::barycentrics

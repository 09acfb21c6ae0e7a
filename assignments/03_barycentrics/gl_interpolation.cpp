// 03.5 — The GL version. Your code goes here; see framework/contracts/barycentrics.h for the contract.
#include <glad/gl.h>

#include <cstddef>

#include "contracts/barycentrics.h"

namespace gfxlab::barycentrics {

void draw_clip_triangles_gl(const std::vector<ClipVertex>& vertices) {
  // TODO(03.5): one interleaved buffer of ClipVertex, glDrawArrays, as contracts/barycentrics.h says.
  (void)vertices;
}

}  // namespace gfxlab::barycentrics

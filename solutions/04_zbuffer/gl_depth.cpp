// 04.5 — The GL version's depth state (reference solution).
#include <glad/gl.h>

#include "contracts/zbuffer.h"

namespace gfxlab::zbuffer {

namespace {

GLenum gl_compare(DepthCompare compare) {
  switch (compare) {
    case DepthCompare::Never:
      return GL_NEVER;
    case DepthCompare::Less:
      return GL_LESS;
    case DepthCompare::Equal:
      return GL_EQUAL;
    case DepthCompare::LessEqual:
      return GL_LEQUAL;
    case DepthCompare::Greater:
      return GL_GREATER;
    case DepthCompare::NotEqual:
      return GL_NOTEQUAL;
    case DepthCompare::GreaterEqual:
      return GL_GEQUAL;
    case DepthCompare::Always:
      return GL_ALWAYS;
  }
  return GL_LESS;
}

}  // namespace

void set_depth_state_gl(const DepthState& state) {
  const bool reversed = state.format == DepthFormat::ReversedFloat32;
  // Reversed Z needs clip z in [0, w] mapped straight to depth; GL's default maps [-w, w] to [0, 1].
  glClipControl(GL_LOWER_LEFT, reversed ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
  glEnable(GL_DEPTH_TEST);
  // Clear first, with writes on: glClear honours the depth mask.
  glDepthMask(GL_TRUE);
  glClearDepth(reversed ? 0.0 : 1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDepthFunc(gl_compare(state.compare));
  glDepthMask(state.write ? GL_TRUE : GL_FALSE);
}

}  // namespace gfxlab::zbuffer

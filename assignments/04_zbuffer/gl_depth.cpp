// 04.5 — The GL version's depth state. Your code goes here; see framework/modules/zbuffer.h for the
// contract.
#include <glad/gl.h>

#include "modules/zbuffer.h"

namespace gfxlab::zbuffer {

namespace {
// Put helper functions here, inside this anonymous namespace (e.g. DepthCompare -> GL_LESS, ...).
}  // namespace

void set_depth_state_gl(const DepthState& state) {
  // TODO(04.5): glClipControl (GL_ZERO_TO_ONE for reversed Z, else GL_NEGATIVE_ONE_TO_ONE),
  // glEnable(GL_DEPTH_TEST), glClearDepth with the format's far value and glClear(GL_DEPTH_BUFFER_BIT)
  // (glClear writes depth only while glDepthMask is GL_TRUE), glDepthFunc(state.compare as GL's enum),
  // glDepthMask(state.write). The framework left the depth test off.
  (void)state;
}

}  // namespace gfxlab::zbuffer

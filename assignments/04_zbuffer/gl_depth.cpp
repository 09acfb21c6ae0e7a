// 04.5 — The GL version's depth state. Your code goes here; see framework/contracts/zbuffer.h for the
// contract.
#include <glad/gl.h>

#include "contracts/zbuffer.h"

namespace gfxlab::zbuffer {

namespace {
// Put helper functions here, inside this anonymous namespace (e.g. DepthCompare -> GL_LESS, ...).
}  // namespace

void set_depth_state_gl(const DepthState& state) {
  // TODO(04.5): GL's depth state (contracts/zbuffer.h); glClear writes depth only while glDepthMask is on.
  (void)state;
}

}  // namespace gfxlab::zbuffer

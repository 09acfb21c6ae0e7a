// 04.1, 04.2 and 04.4 — Depth storage, the depth test and the depth clear. Your code goes here; see
// framework/contracts/zbuffer.h for the contract.
#include <cmath>

#include "contracts/zbuffer.h"

namespace gfxlab::zbuffer {

namespace {
// Put helper functions here, inside this anonymous namespace, so their names never clash
// with another file's ("duplicate symbol" errors).
}  // namespace

float quantize_depth(float z, DepthFormat format) {
  // TODO(04.4): quantize_depth of contracts/zbuffer.h, in double (a float cannot hold z (2^24 - 1)).
  (void)format;
  return z;
}

bool depth_test(float incoming, float stored, DepthCompare compare) {
  // TODO(04.1): the depth test for each of the eight comparisons, as contracts/zbuffer.h says.
  (void)incoming, (void)stored, (void)compare;
  return true;
}

float clear_depth_value(DepthFormat format) {
  // TODO(04.2): the far plane's depth, as contracts/zbuffer.h says for clear_depth_value.
  (void)format;
  return 1.0f;
}

void clear_depth(DepthBuffer& depth, DepthFormat format) {
  // TODO(04.2): every pixel of `depth` to clear_depth_value(format).
  (void)depth, (void)format;
}

}  // namespace gfxlab::zbuffer

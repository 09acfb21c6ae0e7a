// 04.1, 04.2 and 04.4 — Depth storage, the depth test and the depth clear. Your code goes here; see
// framework/modules/zbuffer.h for the contract.
#include <cmath>

#include "modules/zbuffer.h"

namespace gfxlab::zbuffer {

namespace {
// Put helper functions here, inside this anonymous namespace, so their names never clash
// with another file's ("duplicate symbol" errors).
}  // namespace

float quantize_depth(float z, DepthFormat format) {
  // TODO(04.4): NaN is stored as the format's far value; clamp to [0, 1]; the fixed-point formats
  // round to the nearest of 2^n - 1 steps (compute in double: a float cannot hold z * (2^24 - 1)
  // exactly); the float formats keep z. Replace the placeholder below.
  (void)format;
  return z;
}

bool depth_test(float incoming, float stored, DepthCompare compare) {
  // TODO(04.1): true when `incoming <op> stored` holds, for each of the eight comparisons.
  (void)incoming, (void)stored, (void)compare;
  return true;
}

float clear_depth_value(DepthFormat format) {
  // TODO(04.2): the far plane's depth: 1 for the standard formats, 0 for reversed Z.
  (void)format;
  return 1.0f;
}

void clear_depth(DepthBuffer& depth, DepthFormat format) {
  // TODO(04.2): every pixel of `depth` to clear_depth_value(format).
  (void)depth, (void)format;
}

}  // namespace gfxlab::zbuffer

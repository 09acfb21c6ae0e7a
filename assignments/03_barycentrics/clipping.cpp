// 03.4 — Clipping against one plane in homogeneous clip space. Your code goes here; see
// framework/contracts/barycentrics.h for the contract.
#include "contracts/barycentrics.h"

namespace gfxlab::barycentrics {

namespace {
// Put helper functions here, inside this anonymous namespace, so their names never clash
// with another file's ("duplicate symbol" errors).
}  // namespace

ClipPolygon clip_polygon(const ClipPolygon& polygon, glm::vec4 plane) {
  // TODO(03.4): Sutherland–Hodgman against one plane (contracts/barycentrics.h); placeholder: the input.
  (void)plane;
  return polygon;
}

}  // namespace gfxlab::barycentrics

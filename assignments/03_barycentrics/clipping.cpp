// 03.4 — Clipping against one plane in homogeneous clip space. Your code goes here; see
// framework/modules/barycentrics.h for the contract.
#include "modules/barycentrics.h"

namespace gfxlab::barycentrics {

namespace {
// Put helper functions here, inside this anonymous namespace, so their names never clash
// with another file's ("duplicate symbol" errors).
}  // namespace

ClipPolygon clip_polygon(const ClipPolygon& polygon, glm::vec4 plane) {
  // TODO(03.4): Sutherland–Hodgman against one plane: walk the edges (v, next), keep the corners
  // with dot(plane, position) >= 0, and add the crossing point of every edge whose corners lie on
  // different sides (position, colour and uv interpolated linearly in clip space).
  // Placeholder: the polygon unchanged (wrong for every polygon that crosses the plane).
  (void)plane;
  return polygon;
}

}  // namespace gfxlab::barycentrics

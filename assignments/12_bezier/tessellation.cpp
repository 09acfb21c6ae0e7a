// 12.4 — Tessellation: the uniform grid, each edge's rate, and the adaptive, crack-free
// tessellation stitched to its edges. Your code goes here; see framework/contracts/bezier.h.
#include <glm/geometric.hpp>

#include "contracts/bezier.h"

namespace gfxlab::bezier {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

PatchMesh tessellate_uniform(const Patch& patch, int rate) {
  // TODO(12.4): the (rate + 1)^2 vertices (i / rate, j / rate) with your patch_frame, index
  // i (rate + 1) + j, each cell {a, c, d} and {a, d, b}.
  (void)patch, (void)rate;
  return PatchMesh{};
}

int edge_rate(const ControlPolygon& edge, double tolerance) {
  // TODO(12.4): ceil(sqrt(n (n - 1) M / (8 tolerance))) with M the largest second difference,
  // clamped to [1, kMaxRate].
  (void)edge, (void)tolerance;
  return 1;
}

PatchMesh tessellate_adaptive(const Patch& patch, double tolerance) {
  // TODO(12.4): each edge at its own edge_rate, the inner grid at the largest rate of any row or
  // column, the four trapezoids stitched as strips (the contract's rule); each (u, v) one vertex.
  (void)patch, (void)tolerance;
  return PatchMesh{};
}

}  // namespace gfxlab::bezier

// 02.1 and 02.3 — Edge functions, the inside test and the tie rule. Your code goes here; see
// framework/modules/triangles.h for the contract.
#include "modules/triangles.h"

namespace gfxlab::triangles {

std::int64_t edge_function(FixedPoint a, FixedPoint b, FixedPoint p) {
  // TODO(02.1): the edge function E(a, b, p) = (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x),
  // exact in 64-bit integers: positive when p lies to the left of a -> b.
  (void)a, (void)b, (void)p;
  return 0;
}

bool edge_owns_ties(FixedPoint a, FixedPoint b) {
  // TODO(02.3): true when the directed edge a -> b of a counter-clockwise triangle owns the samples
  // exactly on it: llvmpipe's rule in GL's window coordinates (y up) is left edges (going down) and
  // bottom edges (horizontal, going right).
  (void)a, (void)b;
  return false;
}

bool covers(const FixedTriangle& triangle, FixedPoint p) {
  // TODO(02.1): the inside test. Make the triangle counter-clockwise (swap two corners when its
  // area E(c0, c1, c2) is negative; zero area covers nothing), then p is inside when all three
  // edge functions are positive, or zero on an edge that owns its ties (02.3).
  (void)triangle, (void)p;
  return false;
}

}  // namespace gfxlab::triangles

// 02.1 and 02.3 — Edge functions, the inside test and the tie rule. Your code goes here; see
// framework/contracts/triangles.h for the contract.
#include "contracts/triangles.h"

namespace gfxlab::triangles {

std::int64_t edge_function(FixedPoint a, FixedPoint b, FixedPoint p) {
  // TODO(02.1): the edge function E(a, b, p) of contracts/triangles.h, exact in 64-bit integers.
  (void)a, (void)b, (void)p;
  return 0;
}

bool edge_owns_ties(FixedPoint a, FixedPoint b) {
  // TODO(02.3): the tie rule, as contracts/triangles.h says for edge_owns_ties.
  (void)a, (void)b;
  return false;
}

bool covers(const FixedTriangle& triangle, FixedPoint p) {
  // TODO(02.1): the inside test with three edge functions, as contracts/triangles.h says for covers.
  (void)triangle, (void)p;
  return false;
}

}  // namespace gfxlab::triangles

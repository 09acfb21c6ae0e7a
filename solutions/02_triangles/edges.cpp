// 02.1 and 02.3 — Edge functions, the inside test and the tie rule (reference solution).
#include "contracts/triangles.h"

namespace gfxlab::triangles {

std::int64_t edge_function(FixedPoint a, FixedPoint b, FixedPoint p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

bool edge_owns_ties(FixedPoint a, FixedPoint b) {
  const bool left_edge = b.y < a.y;                  // goes down: the inside is to its right
  const bool bottom_edge = b.y == a.y && b.x > a.x;  // horizontal, goes right: the inside is above
  return left_edge || bottom_edge;
}

bool covers(const FixedTriangle& triangle, FixedPoint p) {
  FixedPoint c0 = triangle.corners[0], c1 = triangle.corners[1], c2 = triangle.corners[2];
  const std::int64_t area = edge_function(c0, c1, c2);
  if (area == 0) return false;
  if (area < 0) std::swap(c1, c2);  // make it counter-clockwise
  // Edge i is opposite corner i: (c1 -> c2), (c2 -> c0), (c0 -> c1).
  const FixedPoint from[3] = {c1, c2, c0}, to[3] = {c2, c0, c1};
  for (int i = 0; i < 3; ++i) {
    const std::int64_t e = edge_function(from[i], to[i], p);
    if (e < 0 || (e == 0 && !edge_owns_ties(from[i], to[i]))) return false;
  }
  return true;
}

}  // namespace gfxlab::triangles

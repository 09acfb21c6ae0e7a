// 11.4 — Local operations: edge flip, edge split and edge collapse. Your code goes here; see
// framework/contracts/meshes.h for the contract (the names a, b, c, d, h, f0, f1 are its picture's).
#include <vector>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

bool flip_edge(HalfEdgeMesh& mesh, int e) {
  // TODO(11.4): find h, a, b, c, d; refuse on a boundary edge, a face that is not a triangle, or c
  // and d the same or already joined (walk c's ring). Then relink the six half-edges into
  // f0 = (d, c, a) and f1 = (c, d, b), and fix the origins, the faces' and a's and b's halfedges.
  (void)mesh, (void)e;
  return false;
}

int split_edge(HalfEdgeMesh& mesh, int e) {
  // TODO(11.4): refuse when a face on e is not a triangle; else append the midpoint m, its new
  // half-edges, edges and faces (f0 = (a, m, c), new (m, b, c); f1 = (b, m, d), new (m, a, d)), and
  // on a boundary edge link m into the boundary loop.
  (void)mesh, (void)e;
  return -1;
}

int collapse_edge(HalfEdgeMesh& mesh, int e) {
  // TODO(11.4): the five tests in the contract's order (the link condition: a's and b's rings share
  // only c and d). Then every half-edge out of b starts at a, the outer half-edges of f0 (and f1)
  // pair up across the removed edges b-c (b-d), the removed records are marked, a moves to the
  // midpoint.
  (void)mesh, (void)e;
  return -1;
}

}  // namespace gfxlab::meshes

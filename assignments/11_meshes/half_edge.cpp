// 11.2 — Building the half-edge mesh from a face list. Your code goes here; see
// framework/contracts/meshes.h for the contract.
#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

HalfEdgeMesh build_half_edge(const IndexedMesh& mesh) {
  // TODO(11.2): a half-edge per face corner (face, origin, next, prev), pairs found through a map
  // from (a, b) to the half-edge a -> b, an edge per pair, a boundary half-edge opposite each
  // unpaired one (linked into its hole's loop), each vertex's halfedge (the boundary one on a
  // boundary). Throw MeshError for the first defect, in the contract's order. validate() tells you
  // which invariant your mesh breaks.
  HalfEdgeMesh out;
  for (const Vec3& p : mesh.positions) out.vertices.push_back({p, -1});
  return out;
}

}  // namespace gfxlab::meshes

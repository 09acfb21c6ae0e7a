// 11.6 — Simplification by quadric error (Garland-Heckbert). Your code goes here; see
// framework/contracts/meshes.h for the contract.
#include <cmath>
#include <queue>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

HalfEdgeMesh simplify(const HalfEdgeMesh& mesh, int target_faces) {
  // TODO(11.6): each vertex's quadric (its faces' planes, and the boundary edges' perpendicular
  // planes); each edge's best point (A x = -b, or the best of a, b and the midpoint when A is
  // singular) and cost in a priority queue; pop the cheapest, collapse it with your collapse_edge
  // (skip it when refused or stale), move the kept vertex to the point, give it the summed quadric,
  // and queue the edges around it again, until at most target_faces faces are left.
  (void)target_faces;
  return mesh;
}

}  // namespace gfxlab::meshes

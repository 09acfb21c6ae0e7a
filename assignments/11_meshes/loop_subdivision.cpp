// 11.5 — Loop subdivision and its limit positions. Your code goes here; see
// framework/contracts/meshes.h for the contract (the rules are in its picture).
#include <cmath>
#include <vector>

#include <glm/gtc/constants.hpp>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

IndexedMesh loop_subdivide(const HalfEdgeMesh& mesh, const LoopOptions& options) {
  // TODO(11.5): V + E positions: each vertex's even position from one walk around it (count its
  // sharp edges: boundary or options.creases[e]), each edge's odd position from a, b and the third
  // vertices c = origin(prev(h)), d = origin(prev(pair(h))); then four faces per face, in the
  // contract's order.
  (void)mesh, (void)options;
  return {};
}

std::vector<Vec3> loop_limit_positions(const HalfEdgeMesh& mesh, const LoopOptions& options) {
  // TODO(11.5): per vertex: chi = 1 / (3 / (8 beta) + n) for a smooth one, 2/3 and 1/6 along a
  // crease or the boundary, the position itself at a corner or an isolated vertex.
  (void)mesh, (void)options;
  return {};
}

}  // namespace gfxlab::meshes

// 11.3 — Traversal: one-rings, face loops, boundary loops, topology and vertex normals. Your code
// goes here; see framework/contracts/meshes.h for the contract.
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

std::vector<int> one_ring(const HalfEdgeMesh& mesh, int v) {
  // TODO(11.3): from vertices[v].halfedge, h = next(pair(h)) until back; each h's destination.
  (void)mesh, (void)v;
  return {};
}

std::vector<int> face_vertices(const HalfEdgeMesh& mesh, int f) {
  // TODO(11.3): from faces[f].halfedge, h = next(h) until back; each h's origin.
  (void)mesh, (void)f;
  return {};
}

std::vector<std::vector<int>> boundary_loops(const HalfEdgeMesh& mesh) {
  // TODO(11.3): each boundary half-edge (face -1) not yet seen starts a loop; walk it by next.
  (void)mesh;
  return {};
}

Topology topology(const HalfEdgeMesh& mesh) {
  // TODO(11.3): V (vertices in a face), E, F, B, C (a flood fill over faces through pairs),
  // chi = V - E + F, genus = (2 C - chi - B) / 2, and the isolated vertices.
  (void)mesh;
  return Topology{};
}

std::vector<Vec3> vertex_normals(const HalfEdgeMesh& mesh) {
  // TODO(11.3): walk each vertex's one-ring; each face corner adds its unit normal weighted by its
  // angle; the contract says what a vertex with no proper corner, or a sum of zero, gets.
  (void)mesh;
  return {};
}

}  // namespace gfxlab::meshes

// 11.1 — Soup to indexed mesh: welding corners into vertices. Your code goes here; see
// framework/contracts/meshes.h for the contract.
#include <glm/geometric.hpp>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

IndexedMesh weld(const std::vector<Corner>& soup, double tolerance) {
  // TODO(11.1): corners in soup order; each joins the lowest-numbered vertex within `tolerance`
  // (0: exactly equal, -0.0 == 0.0) or becomes a new one with its attributes; one face a triangle,
  // degenerates left out. Use a hash (tolerance 0) or a grid of cells 2 tolerance wide: the big
  // checks time out on a comparison of every corner with every vertex.
  (void)soup, (void)tolerance;
  return IndexedMesh{};
}

}  // namespace gfxlab::meshes

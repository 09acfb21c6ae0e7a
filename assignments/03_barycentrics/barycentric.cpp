// 03.1, 03.2 and 03.3 — Barycentric coordinates, interpolation and perspective correction. Your code
// goes here; see framework/contracts/barycentrics.h for the contract.
#include "contracts/barycentrics.h"

namespace gfxlab::barycentrics {

namespace {
// Put helper functions here, inside this anonymous namespace, so their names never clash
// with another file's ("duplicate symbol" errors).
}  // namespace

glm::dvec3 barycentric_from_edges(const std::array<std::int64_t, 3>& edges, std::int64_t twice_area) {
  // TODO(03.1): the area ratios, as contracts/barycentrics.h says for barycentric_from_edges.
  (void)edges;
  (void)twice_area;
  return glm::dvec3(1, 0, 0);
}

glm::dvec3 barycentric(const triangles::TriangleSetup& setup, FixedPoint p) {
  // TODO(03.1): the three edge values of `p` with 02's edge_function, then barycentric_from_edges.
  (void)setup;
  (void)p;
  return glm::dvec3(1, 0, 0);
}

glm::dvec3 perspective_correct(glm::dvec3 lambda, glm::dvec3 inv_w) {
  // TODO(03.3): perspective correction, as contracts/barycentrics.h says for perspective_correct.
  (void)inv_w;
  return lambda;
}

glm::vec4 interpolate(glm::dvec3 weights, glm::vec4 a0, glm::vec4 a1, glm::vec4 a2) {
  // TODO(03.2): sum l_i a_i.
  (void)weights;
  (void)a1;
  (void)a2;
  return a0;
}

}  // namespace gfxlab::barycentrics

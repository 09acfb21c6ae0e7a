// 03.1, 03.2 and 03.3 — Barycentric coordinates from edge functions, attribute interpolation and
// perspective correction (reference solution).
#include "contracts/barycentrics.h"

namespace gfxlab::barycentrics {

glm::dvec3 barycentric_from_edges(const std::array<std::int64_t, 3>& edges, std::int64_t twice_area) {
  // The sub-triangle opposite corner i has doubled area E_i(p); its share of the whole is l_i.
  const double area = static_cast<double>(twice_area);
  return {static_cast<double>(edges[0]) / area, static_cast<double>(edges[1]) / area,
          static_cast<double>(edges[2]) / area};
}

glm::dvec3 barycentric(const triangles::TriangleSetup& setup, FixedPoint p) {
  if (setup.twice_area <= 0) return glm::dvec3(0);  // no triangle: no coordinates
  const auto& c = setup.triangle.corners;
  // Edge i runs from corner i+1 to corner i+2 and is opposite corner i.
  const std::array<std::int64_t, 3> edges = {triangles::edge_function(c[1], c[2], p),
                                             triangles::edge_function(c[2], c[0], p),
                                             triangles::edge_function(c[0], c[1], p)};
  return barycentric_from_edges(edges, setup.twice_area);
}

glm::dvec3 perspective_correct(glm::dvec3 lambda, glm::dvec3 inv_w) {
  // a / w and 1 / w are linear in the window: weigh each corner by l_i / w_i and normalise.
  const glm::dvec3 q = lambda * inv_w;
  const double sum = q.x + q.y + q.z;
  if (!(sum > 0)) return lambda;  // only for invalid input (every 1 / w must be > 0)
  return q / sum;
}

glm::vec4 interpolate(glm::dvec3 weights, glm::vec4 a0, glm::vec4 a1, glm::vec4 a2) {
  return glm::vec4(weights.x * glm::dvec4(a0) + weights.y * glm::dvec4(a1) + weights.z * glm::dvec4(a2));
}

}  // namespace gfxlab::barycentrics

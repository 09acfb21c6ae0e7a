#include "geometry/ray.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace gfxlab {

std::optional<RayHit> intersect_triangle(const glm::dvec3& origin, const glm::dvec3& direction,
                                         const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(direction, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-300) return std::nullopt;
  const glm::dvec3 s = origin - a;
  RayHit hit;
  hit.b1 = glm::dot(s, p) / det;
  if (hit.b1 < 0 || hit.b1 > 1) return std::nullopt;
  const glm::dvec3 q = glm::cross(s, e1);
  hit.b2 = glm::dot(direction, q) / det;
  if (hit.b2 < 0 || hit.b1 + hit.b2 > 1) return std::nullopt;
  hit.t = glm::dot(e2, q) / det;
  return hit;
}

}  // namespace gfxlab

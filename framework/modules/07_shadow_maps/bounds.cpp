// Module 07's light framing (bounds.h): the bounding sphere the light's frustum is fitted to. Apart
// from the pipeline because it calls no student code: the grader's judges frame the light with it too.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "modules/07_shadow_maps/bounds.h"

namespace gfxlab::shadow_maps {

ShadowBounds shadow_bounds(const std::vector<glm::vec3>& points) {
  if (points.empty()) return {};
  glm::vec3 lo(points[0]), hi(points[0]);
  for (const glm::vec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  ShadowBounds b;
  b.center = 0.5f * (lo + hi);
  b.radius = std::max(0.5f * glm::length(hi - lo) * 1.05f, 1e-3f);
  if (!std::isfinite(b.radius) || !std::isfinite(b.center.x + b.center.y + b.center.z)) return {};
  return b;
}

}  // namespace gfxlab::shadow_maps

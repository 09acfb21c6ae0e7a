#include "geometry/polygon_clip.h"

#include <cmath>
#include <cstddef>
#include <vector>

namespace gfxlab {

bool cut_from_first_corner(float da, float db, CrossingRule rule) {
  if (rule == CrossingRule::FromFirstCorner) return true;
  return std::fabs(da) < std::fabs(db) || (std::fabs(da) == std::fabs(db) && da >= 0);
}

float plane_distance(const ClipVertex& v, glm::vec4 plane) {
  return v.position.x * plane.x + v.position.y * plane.y + v.position.z * plane.z + v.position.w * plane.w;
}

ClipVertex lerp(const ClipVertex& from, const ClipVertex& to, float t) {
  ClipVertex v;
  v.position = from.position + t * (to.position - from.position);
  v.color = from.color + t * (to.color - from.color);
  v.uv = from.uv + t * (to.uv - from.uv);
  return v;
}

ClipPolygon clip_to_plane(const ClipPolygon& polygon, glm::vec4 plane, CrossingRule rule) {
  const std::size_t n = polygon.size();
  std::vector<float> d(n);
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = plane_distance(polygon[i], plane);
    if (!std::isfinite(d[i])) return {};
  }
  ClipPolygon out;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (d[i] >= 0) out.push_back(polygon[i]);
    if ((d[i] >= 0) == (d[j] >= 0)) continue;
    out.push_back(cut_from_first_corner(d[i], d[j], rule)
                      ? lerp(polygon[i], polygon[j], d[i] / (d[i] - d[j]))
                      : lerp(polygon[j], polygon[i], d[j] / (d[j] - d[i])));
  }
  return out;
}

}  // namespace gfxlab

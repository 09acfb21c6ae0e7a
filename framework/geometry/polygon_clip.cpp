// The clipper's helpers (polygon_clip.h); the clipper itself is polygon_clip_reference.cpp, a reference.
#include "geometry/polygon_clip.h"

#include <cmath>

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

}  // namespace gfxlab

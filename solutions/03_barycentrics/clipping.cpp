// 03.4 — Sutherland–Hodgman clipping against one plane in homogeneous clip space (reference solution).
#include <cmath>

#include "contracts/barycentrics.h"

namespace gfxlab::barycentrics {

namespace {

/// The signed distance of `v` from `plane` (inside when >= 0), summed in the order GL's clipper does.
float plane_distance(const ClipVertex& v, glm::vec4 plane) {
  return v.position.x * plane.x + v.position.y * plane.y + v.position.z * plane.z + v.position.w * plane.w;
}

/// The point at `t` from `from` towards `to`: every attribute linear in clip space.
ClipVertex lerp(const ClipVertex& from, const ClipVertex& to, float t) {
  ClipVertex v;
  v.position = from.position + t * (to.position - from.position);
  v.color = from.color + t * (to.color - from.color);
  v.uv = from.uv + t * (to.uv - from.uv);
  return v;
}

/// The crossing of edge a -> b (one corner inside, one outside), measured from the corner nearer the
/// plane (the inside one when both are as near), so t is small and rounds least.
ClipVertex crossing(const ClipVertex& a, float da, const ClipVertex& b, float db) {
  const bool from_a = std::fabs(da) < std::fabs(db) || (std::fabs(da) == std::fabs(db) && da >= 0);
  return from_a ? lerp(a, b, da / (da - db)) : lerp(b, a, db / (db - da));
}

}  // namespace

ClipPolygon clip_polygon(const ClipPolygon& polygon, glm::vec4 plane) {
  const std::size_t n = polygon.size();
  std::vector<float> d(n);
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = plane_distance(polygon[i], plane);
    if (!std::isfinite(d[i])) return {};  // a NaN or infinite corner: nothing can be kept
  }
  ClipPolygon out;
  out.reserve(n + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    const bool inside = d[i] >= 0, next_inside = d[next] >= 0;
    if (inside) out.push_back(polygon[i]);
    if (inside != next_inside) out.push_back(crossing(polygon[i], d[i], polygon[next], d[next]));
  }
  return out;
}

}  // namespace gfxlab::barycentrics

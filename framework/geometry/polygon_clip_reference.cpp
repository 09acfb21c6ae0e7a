// The framework's Sutherland-Hodgman clipper (polygon_clip.h): a reference of task 03.4, so it is
// in the references' library (gfxlab_truth), which the check runner never links.
#include <cmath>
#include <cstddef>
#include <vector>

#include "geometry/polygon_clip.h"

namespace gfxlab {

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

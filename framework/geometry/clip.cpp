#include "geometry/clip.h"

#include <algorithm>
#include <cmath>

namespace gfxlab {

Rect guard_band(int width, int height) {
  const double w = width, h = height;
  return Rect{{-w, -h}, {2.0 * w, 2.0 * h}};
}

bool is_finite(const Line& line) {
  return std::isfinite(line.start.position.x) && std::isfinite(line.start.position.y) &&
         std::isfinite(line.end.position.x) && std::isfinite(line.end.position.y);
}

std::optional<Line> clip_line(const Line& line, const Rect& rect) {
  if (!is_finite(line)) return std::nullopt;
  const glm::dvec2 p0 = line.start.position;
  const glm::dvec2 d = glm::dvec2(line.end.position) - p0;
  double t_enter = 0.0, t_leave = 1.0;
  int enter_side = -1, leave_side = -1;  // the boundary that set each parameter
  // Each boundary k: the line is inside where p[k] * t <= q[k].
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {p0.x - rect.min.x, rect.max.x - p0.x, p0.y - rect.min.y, rect.max.y - p0.y};
  const double boundary[4] = {rect.min.x, rect.max.x, rect.min.y, rect.max.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return std::nullopt;  // parallel to and outside this boundary
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0 && t > t_enter) {
      t_enter = t;
      enter_side = k;
    } else if (p[k] > 0.0 && t < t_leave) {
      t_leave = t;
      leave_side = k;
    }
  }
  if (t_enter > t_leave) return std::nullopt;
  Line clipped = line;
  // The cut point lies exactly on its boundary; the other coordinate is interpolated. (Computing
  // both as p0 + t d would lose every digit for endpoints ~1e20 away.)
  auto point_at = [&](double t, int side) -> LineVertex {
    glm::dvec2 point = p0 + t * d;
    if (side < 2)
      point.x = boundary[side];
    else
      point.y = boundary[side];
    const float tf = static_cast<float>(t);
    return {glm::vec2(point), line.start.color + (line.end.color - line.start.color) * tf};
  };
  if (enter_side >= 0) clipped.start = point_at(t_enter, enter_side);
  if (leave_side >= 0) clipped.end = point_at(t_leave, leave_side);
  return clipped;
}

}  // namespace gfxlab

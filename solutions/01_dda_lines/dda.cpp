// 01.1 — DDA lines (reference solution).
#include <algorithm>
#include <cmath>
#include <utility>

#include "contracts/dda_lines.h"
#include "geometry/clip.h"

namespace gfxlab::dda_lines {

namespace {

/// round(a) = floor(a + 0.5), the rounding rule of the notes.
long round_half_up(double a) {
  return static_cast<long>(std::floor(a + 0.5));
}

Color lerp(const Color& a, const Color& b, double t) {
  return a + (b - a) * static_cast<float>(std::clamp(t, 0.0, 1.0));
}

}  // namespace

void draw_line_dda(const Line& line, Framebuffer& framebuffer) {
  // Clip first, so that the loop below follows the visible length.
  const std::optional<Line> visible = clip_line(line, guard_band(framebuffer.width(), framebuffer.height()));
  if (!visible) return;

  // Pixel-centre coordinates: pixel (i, j) has its centre at (i, j). Double precision keeps
  // sub-pixel accuracy for endpoints far from the origin.
  double u0 = visible->start.position.x - 0.5, v0 = visible->start.position.y - 0.5;
  double u1 = visible->end.position.x - 0.5, v1 = visible->end.position.y - 0.5;
  Color c0 = visible->start.color, c1 = visible->end.color;

  // Symmetry: step along the major axis (swap x and y for steep lines), left to right.
  const bool steep = std::abs(v1 - v0) > std::abs(u1 - u0);
  if (steep) {
    std::swap(u0, v0);
    std::swap(u1, v1);
  }
  if (u0 > u1) {
    std::swap(u0, u1);
    std::swap(v0, v1);
    std::swap(c0, c1);
  }

  // The loop of the notes: one pixel per column, y advanced by the slope m.
  const double du = u1 - u0;
  const double m = du > 0 ? (v1 - v0) / du : 0.0;
  const long u_first = round_half_up(u0), u_last = round_half_up(u1);
  double v = v0 + m * (static_cast<double>(u_first) - u0);
  for (long u = u_first; u <= u_last; ++u, v += m) {
    const long x = steep ? round_half_up(v) : u;
    const long y = steep ? u : round_half_up(v);
    const double t = du > 0 ? (static_cast<double>(u) - u0) / du : 0.0;
    if (framebuffer.color.contains(static_cast<int>(x), static_cast<int>(y)))
      framebuffer.set_pixel(static_cast<int>(x), static_cast<int>(y), lerp(c0, c1, t));
  }
}

}  // namespace gfxlab::dda_lines

// 01.2 — Bresenham's line algorithm (reference solution).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "contracts/dda_lines.h"
#include "geometry/clip.h"

namespace gfxlab::dda_lines {

namespace {

std::int64_t round_half_up(double a) {
  return static_cast<std::int64_t>(std::floor(a + 0.5));
}

Color lerp(const Color& a, const Color& b, double t) {
  return a + (b - a) * static_cast<float>(std::clamp(t, 0.0, 1.0));
}

}  // namespace

void draw_line_bresenham(const Line& line, Framebuffer& framebuffer) {
  const std::optional<Line> visible = clip_line(line, guard_band(framebuffer.width(), framebuffer.height()));
  if (!visible) return;

  // Round the endpoints to the pixels that hold them (pixel-centre coordinates).
  std::int64_t x0 = round_half_up(visible->start.position.x - 0.5);
  std::int64_t y0 = round_half_up(visible->start.position.y - 0.5);
  std::int64_t x1 = round_half_up(visible->end.position.x - 0.5);
  std::int64_t y1 = round_half_up(visible->end.position.y - 0.5);
  Color c0 = visible->start.color, c1 = visible->end.color;

  // Symmetry: x-major, left to right; y may go down (y_step = -1).
  const bool steep = std::abs(y1 - y0) > std::abs(x1 - x0);
  if (steep) {
    std::swap(x0, y0);
    std::swap(x1, y1);
  }
  if (x0 > x1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
    std::swap(c0, c1);
  }
  const std::int64_t dx = x1 - x0;
  const std::int64_t dy = std::abs(y1 - y0);
  const std::int64_t y_step = y1 >= y0 ? 1 : -1;

  // The integer loop of the notes: D = 2 dy - dx; advance y when D > 0.
  std::int64_t d = 2 * dy - dx;
  std::int64_t y = y0;
  for (std::int64_t x = x0; x <= x1; ++x) {
    const std::int64_t px = steep ? y : x, py = steep ? x : y;
    const double t = dx > 0 ? static_cast<double>(x - x0) / static_cast<double>(dx) : 0.0;
    if (framebuffer.color.contains(static_cast<int>(px), static_cast<int>(py)))
      framebuffer.set_pixel(static_cast<int>(px), static_cast<int>(py), lerp(c0, c1, t));
    if (d > 0) {
      y += y_step;
      d -= 2 * dx;
    }
    d += 2 * dy;
  }
}

}  // namespace gfxlab::dda_lines

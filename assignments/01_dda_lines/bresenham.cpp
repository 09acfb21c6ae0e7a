// 01.2 — Bresenham lines. Your code goes here; see framework/contracts/dda_lines.h for the contract.
#include <cmath>

#include "contracts/dda_lines.h"
#include "geometry/clip.h"

namespace gfxlab::dda_lines {

namespace {
// Put helper functions here, inside this anonymous namespace, so their names never clash
// with another file's ("duplicate symbol" errors).

/// Placeholder: marks the pixel that holds `v`, so the stub draws something visible.
void plot_endpoint(const LineVertex& v, Framebuffer& framebuffer) {
  const int x = static_cast<int>(std::floor(v.position.x)), y = static_cast<int>(std::floor(v.position.y));
  if (framebuffer.color.contains(x, y)) framebuffer.set_pixel(x, y, v.color);
}
}  // namespace

void draw_line_bresenham(const Line& line, Framebuffer& framebuffer) {
  // TODO(01.2): Bresenham's integer loop, every octant: draw_line_bresenham in contracts/dda_lines.h.
  plot_endpoint(line.start, framebuffer);
  plot_endpoint(line.end, framebuffer);
}

}  // namespace gfxlab::dda_lines

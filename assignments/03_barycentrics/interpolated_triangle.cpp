// 03.2 + 03.3 — A triangle with interpolated colours. Your code goes here; see
// framework/contracts/barycentrics.h for the contract.
#include <cmath>

#include "contracts/barycentrics.h"

namespace gfxlab::barycentrics {

namespace {
// Put helper functions here, inside this anonymous namespace, so their names never clash
// with another file's ("duplicate symbol" errors).

/// Placeholder: marks the pixel that holds `v`, so the stub draws something visible.
void plot_corner(const WindowVertex& v, Framebuffer& framebuffer) {
  if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y)) return;
  if (std::fabs(v.position.x) > 1e6f || std::fabs(v.position.y) > 1e6f) return;
  const int x = static_cast<int>(std::floor(v.position.x)), y = static_cast<int>(std::floor(v.position.y));
  if (framebuffer.color.contains(x, y)) framebuffer.set_pixel(x, y, v.color);
}
}  // namespace

void draw_triangle(const WindowTriangle& triangle, Interpolation mode, Framebuffer& framebuffer) {
  // TODO(03.2): 02's setup and edge walk, a colour per covered pixel, as contracts/barycentrics.h says.
  // TODO(03.3): in Perspective mode, correct the weights with perspective_correct; placeholder: corners.
  (void)mode;
  for (const WindowVertex& v : triangle.corners) plot_corner(v, framebuffer);
}

}  // namespace gfxlab::barycentrics

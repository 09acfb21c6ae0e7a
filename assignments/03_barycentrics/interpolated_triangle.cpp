// 03.2 + 03.3 — A triangle with interpolated colours. Your code goes here; see
// framework/modules/barycentrics.h for the contract.
#include <cmath>

#include "modules/barycentrics.h"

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
  // TODO(03.2): snap the corners with to_fixed, prepare with triangles::setup_triangle, walk its box
  // with incremental edge values (as in 02's draw_triangle, one sample at the pixel centre), and
  // write every covered pixel's colour: barycentric_from_edges (03.1), then interpolate (03.2).
  // Mind setup.was_clockwise: the setup's corners 1 and 2 are then the given corners 2 and 1.
  // TODO(03.3): when mode is Interpolation::Perspective, correct the weights with perspective_correct
  // and the corners' inv_w before interpolating.
  // Placeholder: the three corner pixels only.
  (void)mode;
  for (const WindowVertex& v : triangle.corners) plot_corner(v, framebuffer);
}

}  // namespace gfxlab::barycentrics

// 04.1 — One triangle through the z-buffer. Your code goes here; see framework/contracts/zbuffer.h
// for the contract.
#include <algorithm>
#include <cmath>

#include "contracts/barycentrics.h"
#include "contracts/triangles.h"
#include "contracts/zbuffer.h"
#include "geometry/fixed_point.h"

namespace gfxlab::zbuffer {

namespace {
// Put helper functions here, inside this anonymous namespace.

/// Placeholder: marks the pixel that holds corner `v`, so the stub draws something visible.
void plot_corner(const WindowVertex& v, Framebuffer& framebuffer) {
  const int x = static_cast<int>(std::floor(v.position.x)), y = static_cast<int>(std::floor(v.position.y));
  if (framebuffer.color.contains(x, y)) framebuffer.set_pixel(x, y, v.color);
}
}  // namespace

void draw_triangle(const WindowTriangle& triangle, const DepthState& state, Framebuffer& framebuffer,
                   DepthBuffer& depth) {
  // TODO(04.1): through the z-buffer, as contracts/zbuffer.h says; depth test before colour, no allocation.
  (void)state, (void)depth;
  for (const WindowVertex& corner : triangle.corners) plot_corner(corner, framebuffer);
}

}  // namespace gfxlab::zbuffer

// 04.1 — One triangle through the z-buffer. Your code goes here; see framework/modules/zbuffer.h
// for the contract.
#include <algorithm>
#include <cmath>

#include "geometry/fixed_point.h"
#include "modules/barycentrics.h"
#include "modules/triangles.h"
#include "modules/zbuffer.h"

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
  // TODO(04.1): snap the corners (to_fixed) and prepare with 02's setup_triangle (mind its corner
  // swap for clockwise triangles). Walk the box row by row with the incremental edge values; at each
  // covered pixel centre interpolate depth in screen space, z = sum E_i z_i / twice_area, quantize it
  // (04.4) and test it against depth.at(x, y) (04.1) BEFORE computing any colour; when it passes,
  // write the perspective-correct colour (03.1 barycentric_from_edges, 03.3 perspective_correct,
  // 03.2 interpolate) with framebuffer.set_pixel and, when state.write, the quantized depth.
  // Nothing may be allocated per pixel. Replace the placeholder below.
  (void)state, (void)depth;
  for (const WindowVertex& corner : triangle.corners) plot_corner(corner, framebuffer);
}

}  // namespace gfxlab::zbuffer

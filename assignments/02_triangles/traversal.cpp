// 02.2 — Bounding-box traversal with incremental edge functions. Your code goes here; see
// framework/modules/triangles.h for the contract.
#include "modules/triangles.h"

namespace gfxlab::triangles {

namespace {
// Helpers of your own go here, inside this anonymous namespace (no clashes with other files).
}  // namespace

PixelBox bounding_box(const FixedTriangle& triangle, int width, int height) {
  // TODO(02.2): the pixels of the triangle's bounding box, clipped to [0, width) x [0, height).
  // Pixel i spans [256 i - 128, 256 i + 128) in fixed point: mind the rounding of negative values.
  (void)triangle, (void)width, (void)height;
  return {};  // empty
}

TriangleSetup setup_triangle(const FixedTriangle& triangle, int width, int height) {
  // TODO(02.2): orient the corners counter-clockwise (record was_clockwise), compute twice_area,
  // the clipped box, and for each edge i (from corner i+1 to corner i+2) its value at the centre of
  // pixel (box.x0, box.y0), its steps in x and y, and (02.3) its tie threshold inside_from.
  TriangleSetup setup;
  setup.triangle = triangle;
  (void)width, (void)height;
  return setup;
}

void draw_triangle(const TriangleSetup& setup, const SamplePattern& pattern, Color color,
                   SampleBuffer& samples) {
  // TODO(02.2): walk the box row by row, stepping the three edge values by 256 * step per pixel;
  // for every sample of `pattern` (02.4: offsets from the pixel centre) store `color` into
  // samples.at(x, y, s) when all three values are at least inside_from.
  (void)setup, (void)pattern, (void)color, (void)samples;
}

}  // namespace gfxlab::triangles

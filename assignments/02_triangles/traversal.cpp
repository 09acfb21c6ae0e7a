// 02.2 — Bounding-box traversal with incremental edge functions. Your code goes here; see
// framework/contracts/triangles.h for the contract.
#include "contracts/triangles.h"

namespace gfxlab::triangles {

namespace {
// Helpers of your own go here, inside this anonymous namespace (no clashes with other files).
}  // namespace

PixelBox bounding_box(const FixedTriangle& triangle, int width, int height) {
  // TODO(02.2): the clipped bounding box, as contracts/triangles.h says for bounding_box.
  (void)triangle, (void)width, (void)height;
  return {};  // empty
}

TriangleSetup setup_triangle(const FixedTriangle& triangle, int width, int height) {
  // TODO(02.2): orientation, area, box, edge values and steps, inside_from, as contracts/triangles.h says.
  TriangleSetup setup;
  setup.triangle = triangle;
  (void)width, (void)height;
  return setup;
}

void draw_triangle(const TriangleSetup& setup, const SamplePattern& pattern, Color color,
                   SampleBuffer& samples) {
  // TODO(02.2): walk the box stepping the edge values, each sample of `pattern` (contracts/triangles.h).
  (void)setup, (void)pattern, (void)color, (void)samples;
}

}  // namespace gfxlab::triangles

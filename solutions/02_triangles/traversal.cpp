// 02.2 — Bounding-box traversal with incremental edge functions (reference solution).
#include <algorithm>

#include "contracts/triangles.h"

namespace gfxlab::triangles {

namespace {

/// floor(a / b) for b > 0, also for negative a (C++ division truncates towards zero).
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

/// The pixel that holds fixed-point coordinate v: pixel i spans [256 i - 128, 256 i + 128).
std::int64_t pixel_of(std::int64_t v) {
  return floor_div(v + kFixedOne / 2, kFixedOne);
}

int clamp_to(std::int64_t v, int lo, int hi) {
  return static_cast<int>(std::clamp<std::int64_t>(v, lo, hi));
}

}  // namespace

PixelBox bounding_box(const FixedTriangle& triangle, int width, int height) {
  const auto& c = triangle.corners;
  const std::int64_t min_x = std::min({c[0].x, c[1].x, c[2].x}), max_x = std::max({c[0].x, c[1].x, c[2].x});
  const std::int64_t min_y = std::min({c[0].y, c[1].y, c[2].y}), max_y = std::max({c[0].y, c[1].y, c[2].y});
  PixelBox box;
  box.x0 = clamp_to(pixel_of(min_x), 0, width);
  box.x1 = clamp_to(pixel_of(max_x), -1, width - 1);
  box.y0 = clamp_to(pixel_of(min_y), 0, height);
  box.y1 = clamp_to(pixel_of(max_y), -1, height - 1);
  return box;
}

TriangleSetup setup_triangle(const FixedTriangle& triangle, int width, int height) {
  TriangleSetup setup;
  setup.triangle = triangle;
  auto& c = setup.triangle.corners;
  setup.twice_area = edge_function(c[0], c[1], c[2]);
  if (setup.twice_area < 0) {
    std::swap(c[1], c[2]);
    setup.was_clockwise = true;
    setup.twice_area = -setup.twice_area;
  }
  if (setup.twice_area == 0) return setup;  // box stays empty: nothing to draw
  setup.box = bounding_box(setup.triangle, width, height);
  const FixedPoint origin = pixel_centre(setup.box.x0, setup.box.y0);
  for (int i = 0; i < 3; ++i) {
    const FixedPoint a = c[(i + 1) % 3], b = c[(i + 2) % 3];  // edge i is opposite corner i
    setup.edge_at_box_origin[i] = edge_function(a, b, origin);
    setup.step_x[i] = -(b.y - a.y);  // dE/dx
    setup.step_y[i] = b.x - a.x;     // dE/dy
    setup.inside_from[i] = edge_owns_ties(a, b) ? 0 : 1;
  }
  return setup;
}

void draw_triangle(const TriangleSetup& setup, const SamplePattern& pattern, Color color,
                   SampleBuffer& samples) {
  if (setup.twice_area == 0 || setup.box.empty()) return;
  // Each sample's offset from the pixel centre moves every edge value by a constant.
  const int count = pattern.count();
  std::vector<std::array<std::int64_t, 3>> sample_offset(count);
  for (int s = 0; s < count; ++s)
    for (int i = 0; i < 3; ++i)
      sample_offset[s][i] = pattern.offsets[s].x * setup.step_x[i] + pattern.offsets[s].y * setup.step_y[i];

  std::array<std::int64_t, 3> row = setup.edge_at_box_origin;  // edge values at the row's first pixel centre
  for (int y = setup.box.y0; y <= setup.box.y1; ++y) {
    std::array<std::int64_t, 3> e = row;
    for (int x = setup.box.x0; x <= setup.box.x1; ++x) {
      for (int s = 0; s < count; ++s) {
        if (e[0] + sample_offset[s][0] >= setup.inside_from[0] &&
            e[1] + sample_offset[s][1] >= setup.inside_from[1] &&
            e[2] + sample_offset[s][2] >= setup.inside_from[2])
          samples.at(x, y, s) = color;
      }
      for (int i = 0; i < 3; ++i) e[i] += kFixedOne * setup.step_x[i];
    }
    for (int i = 0; i < 3; ++i) row[i] += kFixedOne * setup.step_y[i];
  }
}

}  // namespace gfxlab::triangles

// 04.1 — One triangle through the z-buffer (reference solution).
#include <algorithm>

#include "contracts/barycentrics.h"
#include "contracts/triangles.h"
#include "contracts/zbuffer.h"
#include "geometry/fixed_point.h"

namespace gfxlab::zbuffer {

namespace {

/// floor(a / b) and ceil(a / b) for b > 0, also for negative a.
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
std::int64_t ceil_div(std::int64_t a, std::int64_t b) {
  return -floor_div(-a, b);
}

}  // namespace

void draw_triangle(const WindowTriangle& triangle, const DepthState& state, Framebuffer& framebuffer,
                   DepthBuffer& depth) {
  triangles::FixedTriangle fixed;
  for (int i = 0; i < 3; ++i) {
    const glm::vec3& p = triangle.corners[i].position;
    fixed.corners[i] = to_fixed({p.x, p.y});
  }
  const triangles::TriangleSetup setup =
      triangles::setup_triangle(fixed, framebuffer.width(), framebuffer.height());
  if (setup.twice_area == 0 || setup.box.empty()) return;

  // setup_triangle swapped corners 1 and 2 of a clockwise triangle: pick the attributes to match.
  const int second = setup.was_clockwise ? 2 : 1, third = setup.was_clockwise ? 1 : 2;
  const WindowVertex& a = triangle.corners[0];
  const WindowVertex& b = triangle.corners[second];
  const WindowVertex& c = triangle.corners[third];
  const double inv_area = 1.0 / static_cast<double>(setup.twice_area);
  const glm::dvec3 z(a.position.z, b.position.z, c.position.z);
  const glm::dvec3 inv_w(a.inv_w, b.inv_w, c.inv_w);

  std::array<std::int64_t, 3> per_pixel_x{}, row = setup.edge_at_box_origin;
  for (int i = 0; i < 3; ++i) per_pixel_x[i] = kFixedOne * setup.step_x[i];
  const std::int64_t last = setup.box.x1 - setup.box.x0;

  for (int y = setup.box.y0; y <= setup.box.y1; ++y) {
    // The span of the row inside all three edges: E_i + k step >= inside_from for k in [first, end].
    std::int64_t first = 0, end = last;
    for (int i = 0; i < 3; ++i) {
      const std::int64_t step = per_pixel_x[i], need = setup.inside_from[i] - row[i];
      if (step > 0)
        first = std::max(first, ceil_div(need, step));
      else if (step < 0)
        end = std::min(end, floor_div(-need, -step));
      else if (need > 0)
        end = -1;  // parallel to the row and outside it
    }
    std::array<std::int64_t, 3> e{};
    for (int i = 0; i < 3; ++i) e[i] = row[i] + first * per_pixel_x[i];
    for (std::int64_t k = first; k <= end; ++k) {
      const int x = setup.box.x0 + static_cast<int>(k);
      // Early depth test: screen-space depth (03.1's weights E_i / area), quantized, before any colour.
      const double interpolated = (static_cast<double>(e[0]) * z[0] + static_cast<double>(e[1]) * z[1] +
                                   static_cast<double>(e[2]) * z[2]) *
                                  inv_area;
      const float incoming = quantize_depth(static_cast<float>(interpolated), state.format);
      float& stored = depth.at(x, y);
      if (depth_test(incoming, stored, state.compare)) {
        const glm::dvec3 lambda = barycentrics::barycentric_from_edges(e, setup.twice_area);
        const glm::dvec3 weights = barycentrics::perspective_correct(lambda, inv_w);
        framebuffer.set_pixel(x, y, barycentrics::interpolate(weights, a.color, b.color, c.color));
        if (state.write) stored = incoming;
      }
      for (int i = 0; i < 3; ++i) e[i] += per_pixel_x[i];
    }
    for (int i = 0; i < 3; ++i) row[i] += kFixedOne * setup.step_y[i];
  }
}

}  // namespace gfxlab::zbuffer

// 03.2 + 03.3 — A triangle with interpolated colours: 02's setup and incremental edge values,
// barycentric coordinates at every covered pixel centre (reference solution).
#include <utility>

#include "contracts/barycentrics.h"

namespace gfxlab::barycentrics {

void draw_triangle(const WindowTriangle& triangle, Interpolation mode, Framebuffer& framebuffer) {
  triangles::FixedTriangle fixed;
  for (int i = 0; i < 3; ++i) {
    const glm::vec3& p = triangle.corners[i].position;
    fixed.corners[i] = to_fixed({p.x, p.y});
  }
  const triangles::TriangleSetup setup =
      triangles::setup_triangle(fixed, framebuffer.width(), framebuffer.height());
  if (setup.twice_area == 0 || setup.box.empty()) return;

  // The setup's corner i is the given corner i, except that a clockwise triangle swaps 1 and 2.
  std::array<const WindowVertex*, 3> corner = {&triangle.corners[0], &triangle.corners[1],
                                               &triangle.corners[2]};
  if (setup.was_clockwise) std::swap(corner[1], corner[2]);
  const glm::dvec3 inv_w(corner[0]->inv_w, corner[1]->inv_w, corner[2]->inv_w);

  std::array<std::int64_t, 3> row = setup.edge_at_box_origin;  // edge values at the row's first pixel centre
  for (int y = setup.box.y0; y <= setup.box.y1; ++y) {
    std::array<std::int64_t, 3> e = row;
    for (int x = setup.box.x0; x <= setup.box.x1; ++x) {
      if (e[0] >= setup.inside_from[0] && e[1] >= setup.inside_from[1] && e[2] >= setup.inside_from[2]) {
        glm::dvec3 weights = barycentric_from_edges(e, setup.twice_area);                       // 03.1
        if (mode == Interpolation::Perspective) weights = perspective_correct(weights, inv_w);  // 03.3
        framebuffer.set_pixel(x, y,
                              interpolate(weights, corner[0]->color, corner[1]->color, corner[2]->color));
      }
      for (int i = 0; i < 3; ++i) e[i] += kFixedOne * setup.step_x[i];
    }
    for (int i = 0; i < 3; ++i) row[i] += kFixedOne * setup.step_y[i];
  }
}

}  // namespace gfxlab::barycentrics

// Module 02's ground truth (truth.h): exact coverage by 16 x 16 samples a pixel, in double.
#include "modules/02_triangles/truth.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/fixed_point.h"

namespace gfxlab::triangles {

namespace {

/// The double-precision edge function of a -> b at p (positive to the left).
double edge(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

/// Left or bottom edge of a counter-clockwise triangle (y up): the edge owns the samples on it.
bool owns(glm::dvec2 a, glm::dvec2 b) {
  return b.y < a.y || (b.y == a.y && b.x > a.x);
}

}  // namespace

Image coverage_ground_truth(const PreparedTriangles& prepared, int width, int height,
                            const Color& background) {
  constexpr int kGrid = 16;  // 16 x 16 samples per pixel
  const std::size_t count = prepared.mesh.triangle_count();
  struct Exact {
    glm::dvec2 c[3];
    Color color;
    int y0, y1;
  };
  std::vector<Exact> exact;
  exact.reserve(count);
  for (std::size_t t = 0; t < count; ++t) {
    const FixedTriangle f = fixed_triangle(prepared.mesh, t, prepared.viewport);
    Exact e;
    for (int k = 0; k < 3; ++k) e.c[k] = to_window(f.corners[k]);
    if (edge(e.c[0], e.c[1], e.c[2]) < 0) std::swap(e.c[1], e.c[2]);
    e.color = prepared.mesh.vertices[prepared.mesh.indices[3 * t + 2]].color;
    const double lo = std::min({e.c[0].y, e.c[1].y, e.c[2].y}), hi = std::max({e.c[0].y, e.c[1].y, e.c[2].y});
    e.y0 = static_cast<int>(std::clamp(std::floor(lo), 0.0, static_cast<double>(height)));
    e.y1 = static_cast<int>(std::clamp(std::floor(hi), -1.0, static_cast<double>(height - 1)));
    if (edge(e.c[0], e.c[1], e.c[2]) > 0) exact.push_back(e);
  }
  Image out(width, height);
  // One row of pixels at a time: the colour of every sample of the row, the last covering triangle's.
  std::vector<Color> row(static_cast<std::size_t>(width) * kGrid * kGrid);
  for (int y = 0; y < height; ++y) {
    std::fill(row.begin(), row.end(), background);
    for (const Exact& e : exact) {
      if (y < e.y0 || y > e.y1) continue;
      const double lo = std::min({e.c[0].x, e.c[1].x, e.c[2].x}),
                   hi = std::max({e.c[0].x, e.c[1].x, e.c[2].x});
      const int x0 = static_cast<int>(std::clamp(std::floor(lo), 0.0, static_cast<double>(width)));
      const int x1 = static_cast<int>(std::clamp(std::floor(hi), -1.0, static_cast<double>(width - 1)));
      for (int x = x0; x <= x1; ++x)
        for (int j = 0; j < kGrid; ++j)
          for (int i = 0; i < kGrid; ++i) {
            const glm::dvec2 p(x + (i + 0.5) / kGrid, y + (j + 0.5) / kGrid);
            bool in = true;
            for (int k = 0; k < 3 && in; ++k) {
              const glm::dvec2 a = e.c[(k + 1) % 3], b = e.c[(k + 2) % 3];
              const double v = edge(a, b, p);
              in = v > 0 || (v == 0 && owns(a, b));
            }
            if (in) row[(static_cast<std::size_t>(x) * kGrid + j) * kGrid + i] = e.color;
          }
    }
    for (int x = 0; x < width; ++x) {
      Color sum(0);
      for (int s = 0; s < kGrid * kGrid; ++s) sum += row[static_cast<std::size_t>(x) * kGrid * kGrid + s];
      out.at(x, y) = sum / static_cast<float>(kGrid * kGrid);
    }
  }
  return out;
}

}  // namespace gfxlab::triangles

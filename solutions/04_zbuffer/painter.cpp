// 04.3 — The painter's algorithm: draw back to front (reference solution).
#include <algorithm>
#include <numeric>

#include "contracts/zbuffer.h"

namespace gfxlab::zbuffer {

std::vector<std::size_t> painters_order(const std::vector<WindowTriangle>& triangles, bool reversed) {
  std::vector<double> mean_depth(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    double sum = 0;
    for (const WindowVertex& corner : triangles[i].corners) sum += corner.position.z;
    mean_depth[i] = sum / 3.0;
  }
  std::vector<std::size_t> order(triangles.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Farthest first: the largest depth, or with reversed Z the smallest.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return reversed ? mean_depth[a] < mean_depth[b] : mean_depth[a] > mean_depth[b];
  });
  return order;
}

}  // namespace gfxlab::zbuffer

// 04.3 — The painter's algorithm: draw back to front. Your code goes here; see
// framework/modules/zbuffer.h for the contract.
#include <algorithm>
#include <numeric>

#include "modules/zbuffer.h"

namespace gfxlab::zbuffer {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

std::vector<std::size_t> painters_order(const std::vector<WindowTriangle>& triangles, bool reversed) {
  // TODO(04.3): sort the indices back to front by the mean window depth of each triangle's corners
  // (farthest first: largest depth, or smallest when `reversed`); keep ties in input order
  // (std::stable_sort). The placeholder keeps the input order.
  (void)reversed;
  std::vector<std::size_t> order(triangles.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  return order;
}

}  // namespace gfxlab::zbuffer

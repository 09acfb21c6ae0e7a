// 04.3 — The painter's algorithm: draw back to front. Your code goes here; see
// framework/contracts/zbuffer.h for the contract.
#include <algorithm>
#include <numeric>

#include "contracts/zbuffer.h"

namespace gfxlab::zbuffer {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

std::vector<std::size_t> painters_order(const std::vector<WindowTriangle>& triangles, bool reversed) {
  // TODO(04.3): back to front, as contracts/zbuffer.h says for painters_order; placeholder: as given.
  (void)reversed;
  std::vector<std::size_t> order(triangles.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  return order;
}

}  // namespace gfxlab::zbuffer

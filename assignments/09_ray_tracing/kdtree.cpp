// 09.5 — The k-d tree: built with the binned surface area heuristic of Wald and Havran (2006), empty
// space cut off with a bonus, flattened depth first; its traversal clips the ray to the root cell and
// walks the cells front to back with a stack. Your code goes here; see
// framework/contracts/ray_tracing.h for the contract.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "contracts/ray_tracing.h"

namespace gfxlab::ray_tracing {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

KdTree build_kdtree(const std::vector<Aabb>& boxes, const KdSettings& settings) {
  // TODO(09.5): the binned SAH k-d tree, as contracts/ray_tracing.h says for build_kdtree; placeholder:
  // one empty leaf (nothing is ever hit).
  (void)boxes, (void)settings;
  return KdTree{{KdNode{}}, {}, {}};
}

Hit kdtree_closest_hit(const KdTree& tree, const std::vector<Triangle>& triangles, const Ray& ray,
                       bool watertight, TraversalStats* stats) {
  // TODO(09.5): the front-to-back traversal, as contracts/ray_tracing.h says for kdtree_closest_hit.
  (void)tree, (void)triangles, (void)ray, (void)watertight, (void)stats;
  return Hit{};
}

}  // namespace gfxlab::ray_tracing

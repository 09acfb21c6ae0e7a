// 09.3 — Building a BVH; 09.4 — traversing it. Your code goes here; see
// framework/contracts/ray_tracing.h for the contract.
#include <algorithm>
#include <array>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "contracts/ray_tracing.h"

namespace gfxlab::ray_tracing {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

Bvh build_bvh(const std::vector<Aabb>& boxes, const BvhSettings& settings) {
  // TODO(09.3): median split and binned SAH, flattened depth first, as contracts/ray_tracing.h says
  // for build_bvh. For now: one leaf of everything (correct, and as slow as brute force).
  (void)settings;
  Bvh bvh;
  if (boxes.empty()) return bvh;
  BvhNode leaf;
  for (const Aabb& box : boxes) leaf.bounds = enclose(leaf.bounds, box);
  leaf.count = static_cast<int>(boxes.size());
  bvh.nodes.push_back(leaf);
  for (std::size_t i = 0; i < boxes.size(); ++i) bvh.order.push_back(static_cast<int>(i));
  return bvh;
}

bool intersect_box(const Ray& ray, glm::vec3 inverse, const Aabb& box, float t_max, float* t_entry) {
  // TODO(09.4): the slab test, as contracts/ray_tracing.h says for intersect_box.
  (void)ray, (void)inverse, (void)box, (void)t_max, (void)t_entry;
  return false;
}

Hit bvh_closest_hit(const Bvh& bvh, const std::vector<Triangle>& triangles, const Ray& ray, bool watertight,
                    TraversalStats* stats) {
  // TODO(09.4): the nearest hit, near child first, as contracts/ray_tracing.h says for bvh_closest_hit.
  (void)bvh, (void)triangles, (void)ray, (void)watertight, (void)stats;
  return {};
}

bool bvh_any_hit(const Bvh& bvh, const std::vector<Triangle>& triangles, const Ray& ray, bool watertight,
                 TraversalStats* stats) {
  // TODO(09.4): any hit (shadow rays), as contracts/ray_tracing.h says for bvh_any_hit.
  (void)bvh, (void)triangles, (void)ray, (void)watertight, (void)stats;
  return false;
}

}  // namespace gfxlab::ray_tracing

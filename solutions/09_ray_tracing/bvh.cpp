// 09.3 — Building a bounding volume hierarchy (median split and binned SAH), flattened depth first;
// 09.4 — its traversal: the slab test, nearest hit (near child first, pruned by the nearest t so
// far) and any hit (shadow rays).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "contracts/ray_tracing.h"

namespace gfxlab::ray_tracing {

namespace {

/// A primitive as the builder sees it.
struct Item {
  int primitive = 0;
  Aabb box;
  glm::vec3 center{0.0f};
};

/// A node still to build: items [begin, end), and the interior node whose second child it is (-1:
/// none, the root or a first child).
struct Task {
  std::size_t begin = 0, end = 0;
  int parent = -1;
  int depth = 0;
};

/// Where to split a node: items whose centroid bin along `axis` is below `plane` go first.
struct Split {
  int axis = -1;  ///< -1: make a leaf
  float cost = std::numeric_limits<float>::infinity();
  int plane = 0;  ///< SAH: the number of bins on the first side
};

int largest_axis(glm::vec3 extent) {
  if (extent.x >= extent.y && extent.x >= extent.z) return 0;
  return extent.y >= extent.z ? 1 : 2;
}

int bin_of(float center, float lo, float extent, int bins) {
  const int b = static_cast<int>(static_cast<float>(bins) * (center - lo) / extent);
  return std::clamp(b, 0, bins - 1);
}

/// The cheapest SAH plane over every axis with a nonzero centroid extent.
Split sah_split(const std::vector<Item>& items, std::size_t begin, std::size_t end, const Aabb& bounds,
                const Aabb& centers, const BvhSettings& settings) {
  constexpr int kMaxBins = 64;
  const int bins = std::clamp(settings.bins, 2, kMaxBins);
  const float area = surface_area(bounds);
  Split best;
  for (int axis = 0; axis < 3; ++axis) {
    const float lo = centers.lo[axis], extent = centers.hi[axis] - centers.lo[axis];
    if (!(extent > 0.0f)) continue;
    std::array<Aabb, kMaxBins> box{};
    std::array<int, kMaxBins> count{};
    for (std::size_t i = begin; i < end; ++i) {
      const int b = bin_of(items[i].center[axis], lo, extent, bins);
      box[static_cast<std::size_t>(b)] = enclose(box[static_cast<std::size_t>(b)], items[i].box);
      ++count[static_cast<std::size_t>(b)];
    }
    // Sweep from the right to get each plane's right side, then from the left.
    std::array<float, kMaxBins> right_area{};
    std::array<int, kMaxBins> right_count{};
    Aabb right;
    int n = 0;
    for (int b = bins - 1; b > 0; --b) {
      right = enclose(right, box[static_cast<std::size_t>(b)]);
      n += count[static_cast<std::size_t>(b)];
      right_area[static_cast<std::size_t>(b)] = surface_area(right);
      right_count[static_cast<std::size_t>(b)] = n;
    }
    Aabb left;
    int m = 0;
    for (int plane = 1; plane < bins; ++plane) {
      left = enclose(left, box[static_cast<std::size_t>(plane - 1)]);
      m += count[static_cast<std::size_t>(plane - 1)];
      const int k = right_count[static_cast<std::size_t>(plane)];
      if (m == 0 || k == 0) continue;  // one side empty
      const float cost =
          settings.traversal_cost + (surface_area(left) * static_cast<float>(m) +
                                     right_area[static_cast<std::size_t>(plane)] * static_cast<float>(k)) /
                                        area;
      if (cost < best.cost) best = {axis, cost, plane};
    }
  }
  return best;
}

/// Splits items [begin, end) and returns where the second child's items start (begin or end: no split).
std::size_t partition(std::vector<Item>& items, std::size_t begin, std::size_t end, const Aabb& bounds,
                      const Aabb& centers, const BvhSettings& settings) {
  const std::size_t n = end - begin;
  const glm::vec3 extent = centers.hi - centers.lo;
  const auto median = [&] {
    const int axis = largest_axis(extent);
    const std::size_t mid = begin + n / 2;
    std::nth_element(items.begin() + static_cast<std::ptrdiff_t>(begin),
                     items.begin() + static_cast<std::ptrdiff_t>(mid),
                     items.begin() + static_cast<std::ptrdiff_t>(end), [axis](const Item& a, const Item& b) {
                       return a.center[axis] < b.center[axis] ||
                              (a.center[axis] == b.center[axis] && a.primitive < b.primitive);
                     });
    return mid;
  };
  if (settings.split == BvhSplit::Median) return median();
  const Split split = sah_split(items, begin, end, bounds, centers, settings);
  if (split.axis < 0) return median();  // every plane leaves a side empty
  if (split.cost >= static_cast<float>(n) &&
      n <= 4 * static_cast<std::size_t>(std::max(settings.max_leaf, 1)))
    return begin;  // testing every primitive is cheaper: a leaf
  const int axis = split.axis, bins = std::clamp(settings.bins, 2, 64);
  const float lo = centers.lo[axis], width = extent[axis];
  const auto first = std::partition(
      items.begin() + static_cast<std::ptrdiff_t>(begin), items.begin() + static_cast<std::ptrdiff_t>(end),
      [&](const Item& item) { return bin_of(item.center[axis], lo, width, bins) < split.plane; });
  return static_cast<std::size_t>(first - items.begin());
}

}  // namespace

Bvh build_bvh(const std::vector<Aabb>& boxes, const BvhSettings& settings) {
  Bvh bvh;
  if (boxes.empty()) return bvh;
  std::vector<Item> items(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i)
    items[i] = {static_cast<int>(i), boxes[i], centroid(boxes[i])};
  const std::size_t max_leaf = static_cast<std::size_t>(std::max(settings.max_leaf, 1));
  std::vector<Task> stack = {{0, items.size(), -1, 0}};
  while (!stack.empty()) {  // an explicit stack: a skewed tree cannot overflow the call stack
    const Task task = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(bvh.nodes.size());
    if (task.parent >= 0) bvh.nodes[static_cast<std::size_t>(task.parent)].first = index;
    BvhNode node;
    Aabb centers;
    for (std::size_t i = task.begin; i < task.end; ++i) {
      node.bounds = enclose(node.bounds, items[i].box);
      centers = enclose(centers, items[i].center);
    }
    const std::size_t n = task.end - task.begin;
    const bool leaf = n <= max_leaf || centers.lo == centers.hi || task.depth >= kMaxBvhDepth;
    const std::size_t mid =
        leaf ? task.begin : partition(items, task.begin, task.end, node.bounds, centers, settings);
    if (mid == task.begin || mid == task.end) {  // a leaf
      node.first = static_cast<int>(task.begin);
      node.count = static_cast<int>(n);
      bvh.nodes.push_back(node);
      continue;
    }
    node.axis = largest_axis(centers.hi - centers.lo);
    bvh.nodes.push_back(node);
    stack.push_back({mid, task.end, index, task.depth + 1});  // the second child, after the whole first one
    stack.push_back({task.begin, mid, -1, task.depth + 1});   // the first child: the next node
  }
  bvh.order.reserve(items.size());
  for (const Item& item : items) bvh.order.push_back(item.primitive);
  return bvh;
}

bool intersect_box(const Ray& ray, glm::vec3 inverse, const Aabb& box, float t_max, float* t_entry) {
  // The far distance grows by 2 gamma(3) (Pharr, Jakob, Humphreys): rounding never loses a box a
  // triangle on its face is hit in.
  constexpr float kRoundUp = 1.0f + 2.0f * 3.0f * std::numeric_limits<float>::epsilon();
  float t0 = ray.t_min, t1 = t_max;
  for (int axis = 0; axis < 3; ++axis) {
    const float o = ray.origin[axis];
    if (ray.direction[axis] == 0.0f) {  // parallel to the slab: inside it or never
      if (!(o >= box.lo[axis] && o <= box.hi[axis])) return false;
      continue;
    }
    float near = (box.lo[axis] - o) * inverse[axis];
    float far = (box.hi[axis] - o) * inverse[axis];
    if (near > far) std::swap(near, far);
    far *= kRoundUp;
    t0 = near > t0 ? near : t0;
    t1 = far < t1 ? far : t1;
    if (!(t0 <= t1)) return false;
  }
  if (t_entry) *t_entry = t0;
  return true;
}

namespace {

constexpr int kStackSize = kMaxBvhDepth + 2;

bool valid(const Ray& ray) {
  const float d2 = glm::dot(ray.direction, ray.direction);
  return d2 > 0.0f && std::isfinite(d2) && std::isfinite(ray.origin.x) && std::isfinite(ray.origin.y) &&
         std::isfinite(ray.origin.z);
}

TriangleHit test(const Triangle& triangle, const Ray& ray, bool watertight) {
  return watertight ? intersect_triangle_watertight(ray, triangle.a, triangle.b, triangle.c)
                    : intersect_triangle(ray, triangle.a, triangle.b, triangle.c);
}

/// Whether `candidate` (t, primitive) is nearer than `best`: smaller t, ties to the smaller index.
bool nearer(float t, int primitive, const Hit& best) {
  return t < best.t || (t == best.t && primitive < best.primitive);
}

/// The t up to which a box may be entered and still hold the nearest hit (ties within rounding).
float reach(float best_t) {
  return best_t + kTieRoom * std::abs(best_t);
}

/// A node waiting on the stack, with the t at which the ray enters its box.
struct Pending {
  int node = 0;
  float entry = 0.0f;
};

}  // namespace

Hit bvh_closest_hit(const Bvh& bvh, const std::vector<Triangle>& triangles, const Ray& ray, bool watertight,
                    TraversalStats* stats) {
  Hit best;
  if (bvh.nodes.empty() || !valid(ray)) return best;
  const glm::vec3 inverse = 1.0f / ray.direction;
  TraversalStats count;
  std::array<Pending, kStackSize> stack;
  int top = 0;
  float entry = 0.0f;
  ++count.nodes;
  if (intersect_box(ray, inverse, bvh.nodes[0].bounds, ray.t_max, &entry)) stack[top++] = {0, entry};
  while (top > 0) {
    const Pending pending = stack[--top];
    if (pending.entry > reach(best.t)) continue;  // entered beyond the nearest hit so far
    const BvhNode& node = bvh.nodes[static_cast<std::size_t>(pending.node)];
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const int primitive = bvh.order[static_cast<std::size_t>(k)];
        ++count.primitives;
        const TriangleHit h = test(triangles[static_cast<std::size_t>(primitive)], ray, watertight);
        if (h.hit && nearer(h.t, primitive, best)) best = {h.t, h.b1, h.b2, primitive};
      }
      continue;
    }
    const int children[2] = {pending.node + 1, node.first};
    float entries[2] = {0.0f, 0.0f};
    bool hit[2];
    for (int c = 0; c < 2; ++c) {
      ++count.nodes;
      hit[c] = intersect_box(ray, inverse, bvh.nodes[static_cast<std::size_t>(children[c])].bounds,
                             reach(best.t), &entries[c]);
    }
    const int near = hit[0] && hit[1] ? (entries[1] < entries[0] ? 1 : 0) : (hit[0] ? 0 : 1);
    if (!hit[0] && !hit[1]) continue;
    if (hit[0] && hit[1] && top < kStackSize) stack[top++] = {children[1 - near], entries[1 - near]};
    if (top < kStackSize) stack[top++] = {children[near], entries[near]};  // popped next: near first
  }
  if (stats) {
    stats->nodes += count.nodes;
    stats->primitives += count.primitives;
  }
  return best;
}

bool bvh_any_hit(const Bvh& bvh, const std::vector<Triangle>& triangles, const Ray& ray, bool watertight,
                 TraversalStats* stats) {
  if (bvh.nodes.empty() || !valid(ray)) return false;
  const glm::vec3 inverse = 1.0f / ray.direction;
  TraversalStats count;
  std::array<int, kStackSize> stack;
  int top = 0;
  bool found = false;
  ++count.nodes;
  if (intersect_box(ray, inverse, bvh.nodes[0].bounds, ray.t_max, nullptr)) stack[top++] = 0;
  while (top > 0 && !found) {
    const int index = stack[--top];
    const BvhNode& node = bvh.nodes[static_cast<std::size_t>(index)];
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count && !found; ++k) {
        ++count.primitives;
        found =
            test(triangles[static_cast<std::size_t>(bvh.order[static_cast<std::size_t>(k)])], ray, watertight)
                .hit;
      }
      continue;
    }
    for (const int child : {node.first, index + 1}) {
      ++count.nodes;
      if (top < kStackSize &&
          intersect_box(ray, inverse, bvh.nodes[static_cast<std::size_t>(child)].bounds, ray.t_max, nullptr))
        stack[top++] = child;
    }
  }
  if (stats) {
    stats->nodes += count.nodes;
    stats->primitives += count.primitives;
  }
  return found;
}

}  // namespace gfxlab::ray_tracing

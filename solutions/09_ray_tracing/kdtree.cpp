// 09.5 — The k-d tree: built with the binned surface area heuristic of Wald and Havran (2006), empty
// space cut off with a bonus, flattened depth first; its traversal clips the ray to the root cell and
// walks the cells front to back with a stack. See framework/contracts/ray_tracing.h for the contract.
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

/// The deepest the builder goes, whatever max_depth asks (the root is at depth 0). A traversal keeps
/// at most one cell per level on its stack, so a stack of kMaxDepth cells always suffices.
constexpr int kMaxDepth = 64;
/// The most bins a node tries along an axis (more only costs build time).
constexpr int kMaxBins = 1024;
/// The rounding allowance, relative, when the traversal compares two t values to skip a cell: a hit
/// on a cell's face, or one tied with a hit in the next cell, is then never lost to rounding.
constexpr float kRoundingSlack = kTieRoom;  // the contract's

// --- The build ---------------------------------------------------------------------------------

/// Whether a box can hold a hit: neither empty nor NaN.
bool usable(const Aabb& box) {
  for (int axis = 0; axis < 3; ++axis)
    if (!(box.lo[axis] <= box.hi[axis])) return false;
  return true;
}

/// The box with infinite coordinates clamped to the largest float, so every cell is finite.
Aabb clamped(const Aabb& box) {
  constexpr float kMax = std::numeric_limits<float>::max();
  return {glm::clamp(box.lo, glm::vec3(-kMax), glm::vec3(kMax)),
          glm::clamp(box.hi, glm::vec3(-kMax), glm::vec3(kMax))};
}

/// 2 (xy + yz + zx) of the cell's extent, in double: a cell may span the whole float range.
double cell_area(const Aabb& cell) {
  const glm::dvec3 e = glm::dvec3(cell.hi) - glm::dvec3(cell.lo);
  return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
}

/// The part of `cell` below (coordinates < position) or above the plane at `position` along `axis`.
Aabb below_part(Aabb cell, int axis, float position) {
  cell.hi[axis] = position;
  return cell;
}
Aabb above_part(Aabb cell, int axis, float position) {
  cell.lo[axis] = position;
  return cell;
}

/// The builder's knobs, made safe: bins in [1, kMaxBins]; max_depth 8 + 1.3 log2(N) when 0 (or
/// less), at most kMaxDepth.
KdSettings checked(const KdSettings& settings, std::size_t n) {
  KdSettings knobs = settings;
  knobs.bins = std::clamp(settings.bins, 1, kMaxBins);
  if (settings.max_depth <= 0)
    knobs.max_depth = static_cast<int>(std::floor(8.0 + 1.3 * std::log2(static_cast<double>(n))));
  knobs.max_depth = std::min(knobs.max_depth, kMaxDepth);
  return knobs;
}

/// A primitive's box clipped to the cell along one axis.
struct Extent {
  float lo = 0.0f, hi = 0.0f;
};

Extent clipped(const Aabb& box, const Aabb& cell, int axis) {
  return {std::max(box.lo[axis], cell.lo[axis]), std::min(box.hi[axis], cell.hi[axis])};
}

/// The sides of the plane at `position` a clipped box reaches: below when it starts below the
/// plane, above when it ends above it; a box lying in the plane goes below only.
bool reaches_below(Extent e, float position) {
  return e.lo < position || (e.lo == position && e.hi == position);
}
bool reaches_above(Extent e, float position) {
  return e.hi > position;
}

/// The bins along one axis: the candidate planes (the bin edges: plane k at lo + (k + 1) extent /
/// bins, rounded to float, so in increasing order) and, for each, the boxes that start and end
/// there: starts[k] boxes reach below plane k and every plane after it, ends[k] boxes reach above
/// every plane before k.
struct AxisBins {
  std::vector<float> planes;
  double lo = 0.0, per_unit = 0.0;  ///< the cell's lo and bins / extent along the axis
  std::vector<int> starts, ends;
};

/// Places the bins - 1 planes inside the cell along `axis` and empties the bins.
void reset(AxisBins* bins, const Aabb& cell, int axis, int count) {
  bins->lo = cell.lo[axis];
  const double extent = static_cast<double>(cell.hi[axis]) - bins->lo;
  bins->per_unit = count / extent;
  bins->planes.clear();
  for (int k = 1; k < count; ++k) bins->planes.push_back(static_cast<float>(bins->lo + extent * k / count));
  bins->starts.assign(bins->planes.size() + 1, 0);
  bins->ends.assign(bins->planes.size() + 1, 0);
}

/// The number of planes below x (with `or_on`: at or below x), from a guess by the even spacing made
/// exact against the planes themselves.
int planes_before(const AxisBins& bins, float x, bool or_on) {
  const int m = static_cast<int>(bins.planes.size());
  const double guess = (x - bins.lo) * bins.per_unit;
  int k = !(guess > 0.0) ? 0 : guess >= m ? m : static_cast<int>(guess);
  const auto before = [&](int i) {
    const float plane = bins.planes[static_cast<std::size_t>(i)];
    return or_on ? plane <= x : plane < x;
  };
  while (k > 0 && !before(k - 1)) --k;
  while (k < m && before(k)) ++k;
  return k;
}

/// Counts a clipped box where it starts (below the planes after its lo; a box lying in a plane also
/// below that plane) and where it ends (above the planes before its hi).
void count_box(AxisBins* bins, Extent e) {
  const bool in_a_plane = e.lo == e.hi;
  ++bins->starts[static_cast<std::size_t>(planes_before(*bins, e.lo, !in_a_plane))];
  ++bins->ends[static_cast<std::size_t>(planes_before(*bins, e.hi, false))];
}

/// A primitive as the builder sees it: its index and its box (clamped). Each node's list of them
/// carries the boxes along, so the binning reads them in order.
struct Item {
  int primitive = 0;
  Aabb box;
};

/// What the recursion shares: the knobs, the tree, and the bins of the node being split.
struct Builder {
  KdSettings settings;
  KdTree tree;
  std::array<AxisBins, 3> bins;
};

/// A split: the plane at `position` along `axis`, its SAH cost and the primitives on each side.
struct Split {
  int axis = -1;  ///< -1: none (a leaf)
  float position = 0.0f;
  double cost = std::numeric_limits<double>::infinity();
  int n_below = 0, n_above = 0;
};

/// The surface areas of the two parts of a cell cut by a plane across `axis`: 2 (face + length rim),
/// with face the area of the cell's face across the axis, rim half that face's perimeter and length
/// each part's extent along the axis.
struct PartAreas {
  double lo = 0.0, hi = 0.0, face = 0.0, rim = 0.0;
  PartAreas(const Aabb& cell, int axis) : lo(cell.lo[axis]), hi(cell.hi[axis]) {
    const double u = static_cast<double>(cell.hi[(axis + 1) % 3]) - cell.lo[(axis + 1) % 3];
    const double v = static_cast<double>(cell.hi[(axis + 2) % 3]) - cell.lo[(axis + 2) % 3];
    face = u * v;
    rim = u + v;
  }
  double below(float position) const { return 2.0 * (face + (position - lo) * rim); }
  double above(float position) const { return 2.0 * (face + (hi - position) * rim); }
};

/// The SAH cost of a split with n_below and n_above primitives on its sides: traversal_cost + (1 -
/// bonus) (A_below N_below + A_above N_above) / A_cell, the empty bonus taken when a side is empty
/// (`per_area`: 1 / A_cell).
double sah_cost(const PartAreas& parts, double per_area, float position, int n_below, int n_above,
                const KdSettings& settings) {
  const double bonus = n_below == 0 || n_above == 0 ? settings.empty_bonus : 0.0;
  return settings.traversal_cost +
         (1.0 - bonus) * (parts.below(position) * n_below + parts.above(position) * n_above) * per_area;
}

/// The cheapest of the candidate planes along `axis`: a sweep over the planes sums the bins into
/// N_below and N_above. Planes that round onto a face of the cell are skipped, and so are planes that
/// keep all N on one side.
Split cheapest_plane(const AxisBins& bins, const Aabb& cell, int axis, int n, const KdSettings& settings) {
  const PartAreas parts(cell, axis);
  const double per_area = 1.0 / cell_area(cell);
  Split best;
  int n_below = 0, n_not_above = 0;
  for (std::size_t k = 0; k < bins.planes.size(); ++k) {
    n_below += bins.starts[k];
    n_not_above += bins.ends[k];
    const float plane = bins.planes[k];
    if (!(plane > cell.lo[axis] && plane < cell.hi[axis])) continue;
    const int n_above = n - n_not_above;
    // A plane that keeps every primitive on one side and copies some to the other splits nothing
    // (flat geometry would be cut into slivers until max_depth); cutting off empty space is fine.
    if ((n_below == n && n_above > 0) || (n_above == n && n_below > 0)) continue;
    const double cost = sah_cost(parts, per_area, plane, n_below, n_above, settings);
    if (cost < best.cost) best = {axis, plane, cost, n_below, n_above};
  }
  return best;
}

/// The cheapest plane of all axes along which the cell has an extent, by binning: each box, clipped
/// to the cell, is counted in the bins of the three axes at once.
Split cheapest_split(Builder& builder, const std::vector<Item>& items, const Aabb& cell) {
  Split best;
  if (!(cell_area(cell) > 0.0)) return best;  // a point or a line: no area to weigh its parts by
  bool has_extent[3];
  for (int axis = 0; axis < 3; ++axis) {
    has_extent[axis] = cell.hi[axis] > cell.lo[axis];
    if (has_extent[axis])
      reset(&builder.bins[static_cast<std::size_t>(axis)], cell, axis, builder.settings.bins);
  }
  for (const Item& item : items)
    for (int axis = 0; axis < 3; ++axis)
      if (has_extent[axis])
        count_box(&builder.bins[static_cast<std::size_t>(axis)], clipped(item.box, cell, axis));
  const int n = static_cast<int>(items.size());
  for (int axis = 0; axis < 3; ++axis) {
    if (!has_extent[axis]) continue;
    const Split split =
        cheapest_plane(builder.bins[static_cast<std::size_t>(axis)], cell, axis, n, builder.settings);
    if (split.cost < best.cost) best = split;
  }
  return best;
}

/// The primitives of each side of `split`, in the order given (so every leaf lists its primitives in
/// increasing order); a primitive that straddles the plane goes to both.
std::pair<std::vector<Item>, std::vector<Item>> distribute(const std::vector<Item>& items, const Aabb& cell,
                                                           const Split& split) {
  std::vector<Item> below, above;
  below.reserve(static_cast<std::size_t>(split.n_below));
  above.reserve(static_cast<std::size_t>(split.n_above));
  for (const Item& item : items) {
    const Extent e = clipped(item.box, cell, split.axis);
    if (reaches_below(e, split.position)) below.push_back(item);
    if (reaches_above(e, split.position)) above.push_back(item);
  }
  return {std::move(below), std::move(above)};
}

/// Makes `node` the leaf of `items`' primitives.
void make_leaf(Builder& builder, std::size_t node, const std::vector<Item>& items) {
  KdTree& tree = builder.tree;
  tree.nodes[node] = {3, 0.0f, static_cast<int>(tree.indices.size()), static_cast<int>(items.size())};
  for (const Item& item : items) tree.indices.push_back(item.primitive);
}

/// Builds the subtree of `cell` (at `depth`) over `items`, depth first: the node, its below subtree
/// right after it, then its above subtree.
void build_node(Builder& builder, std::vector<Item> items, const Aabb& cell, int depth) {
  const std::size_t node = builder.tree.nodes.size();
  builder.tree.nodes.emplace_back();
  const std::size_t n = items.size();
  const bool small = n <= static_cast<std::size_t>(std::max(builder.settings.max_leaf, 0));
  const Split split =
      small || depth >= builder.settings.max_depth ? Split{} : cheapest_split(builder, items, cell);
  if (!(split.cost < static_cast<double>(n))) {  // no plane is cheaper than testing all n (or none)
    make_leaf(builder, node, items);
    return;
  }
  auto [below, above] = distribute(items, cell, split);
  if (below.size() == n && above.size() == n) {  // the split would only copy them
    make_leaf(builder, node, items);
    return;
  }
  items = {};  // the children hold them now
  build_node(builder, std::move(below), below_part(cell, split.axis, split.position), depth + 1);
  const int above_child = static_cast<int>(builder.tree.nodes.size());
  builder.tree.nodes[node] = {split.axis, split.position, above_child, 0};
  build_node(builder, std::move(above), above_part(cell, split.axis, split.position), depth + 1);
}

// --- The traversal -----------------------------------------------------------------------------

/// A cell to visit: its node and the ray's t range [t0, t1] inside it.
struct CellVisit {
  int node = 0;
  float t0 = 0.0f, t1 = 0.0f;
};

/// Whether a ray can hit anything: finite origin, finite nonzero direction, a nonempty t range.
bool traceable(const Ray& ray) {
  for (int axis = 0; axis < 3; ++axis)
    if (!std::isfinite(ray.origin[axis]) || !std::isfinite(ray.direction[axis])) return false;
  const bool moves = ray.direction.x != 0.0f || ray.direction.y != 0.0f || ray.direction.z != 0.0f;
  return moves && ray.t_min < ray.t_max;
}

/// Whether `a` lies after `b` by more than rounding could explain (false for NaN: then nothing is
/// skipped).
bool clearly_after(float a, float b) {
  return a > b + kRoundingSlack * std::abs(b);
}

/// The slab test against the root cell: the ray's t range inside it, [t0, t1] within (t_min, t_max).
/// A ray parallel to a slab is inside it or misses.
bool clip_to_cell(const Ray& ray, const Aabb& cell, CellVisit* root) {
  float t0 = ray.t_min, t1 = ray.t_max;
  for (int axis = 0; axis < 3; ++axis) {
    const float o = ray.origin[axis], d = ray.direction[axis];
    const float lo = cell.lo[axis], hi = cell.hi[axis];
    if (!(lo <= hi)) return false;  // the empty cell (no primitives)
    if (d == 0.0f) {
      if (o < lo || o > hi) return false;
      continue;
    }
    const float t_lo = (lo - o) / d, t_hi = (hi - o) / d;
    t0 = std::max(t0, std::min(t_lo, t_hi));
    t1 = std::min(t1, std::max(t_lo, t_hi));
  }
  if (clearly_after(t0, t1)) return false;
  *root = {0, t0, t1};
  return true;
}

/// Whether node `index` is an interior node whose children exist (and follow it, so a traversal of a
/// malformed tree still ends); anything else is treated as a leaf.
bool is_interior(const KdTree& tree, int index) {
  const KdNode& node = tree.nodes[static_cast<std::size_t>(index)];
  const int size = static_cast<int>(tree.nodes.size());
  return node.axis >= 0 && node.axis < 3 && index + 1 < size && node.first > index && node.first < size;
}

/// The children of an interior node the ray visits, in order: `first`, then `second` when `both`.
struct Descent {
  CellVisit first, second;
  bool both = false;
};

/// The near child is the side the ray is on before it crosses the plane, the far child the side
/// after. Only the near one when the ray crosses after the cell's t1 (or, running parallel, never
/// crosses); only the far one when it crossed before t0 (which covers a plane behind the origin,
/// t_split < 0 <= t0: only the origin's side); else both, split at t_split. A ray lying in the plane
/// visits both over its whole range: a box touching the plane from above is only in the above child.
Descent descend(const KdTree& tree, const CellVisit& cell, const Ray& ray) {
  const KdNode& node = tree.nodes[static_cast<std::size_t>(cell.node)];
  const int below = cell.node + 1, above = node.first;
  const float o = ray.origin[node.axis], d = ray.direction[node.axis];
  if (d == 0.0f) {
    if (o < node.split) return {{below, cell.t0, cell.t1}, {}, false};
    if (o > node.split) return {{above, cell.t0, cell.t1}, {}, false};
    return {{below, cell.t0, cell.t1}, {above, cell.t0, cell.t1}, true};
  }
  const int near = d > 0.0f ? below : above, far = d > 0.0f ? above : below;
  const float t_split = (node.split - o) / d;
  if (clearly_after(t_split, cell.t1)) return {{near, cell.t0, cell.t1}, {}, false};
  if (clearly_after(cell.t0, t_split)) return {{far, cell.t0, cell.t1}, {}, false};
  return {{near, cell.t0, std::min(t_split, cell.t1)}, {far, std::max(t_split, cell.t0), cell.t1}, true};
}

/// Whether a hit at t on `primitive` is nearer than `nearest`: a smaller t, ties to the smaller index.
bool nearer(float t, int primitive, const Hit& nearest) {
  return t < nearest.t || (t == nearest.t && primitive < nearest.primitive);
}

/// Tests the triangles of leaf `index` (indices outside the arrays are skipped), keeping the nearest.
void test_leaf(const KdTree& tree, int index, const std::vector<Triangle>& triangles, const Ray& ray,
               bool watertight, Hit* nearest, TraversalStats* count) {
  const KdNode& leaf = tree.nodes[static_cast<std::size_t>(index)];
  const int size = static_cast<int>(tree.indices.size());
  const int begin = std::clamp(leaf.first, 0, size), end = begin + std::clamp(leaf.count, 0, size - begin);
  for (int k = begin; k < end; ++k) {
    const int primitive = tree.indices[static_cast<std::size_t>(k)];
    if (primitive < 0 || primitive >= static_cast<int>(triangles.size())) continue;
    const Triangle& triangle = triangles[static_cast<std::size_t>(primitive)];
    ++count->primitives;
    const TriangleHit hit = watertight
                                ? intersect_triangle_watertight(ray, triangle.a, triangle.b, triangle.c)
                                : intersect_triangle(ray, triangle.a, triangle.b, triangle.c);
    if (hit.hit && nearer(hit.t, primitive, *nearest)) *nearest = {hit.t, hit.b1, hit.b2, primitive};
  }
}

}  // namespace

KdTree build_kdtree(const std::vector<Aabb>& boxes, const KdSettings& settings) {
  std::vector<Item> items;
  Aabb cell;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (!usable(boxes[i])) continue;  // in no leaf: nothing inside it can be hit
    items.push_back({static_cast<int>(i), clamped(boxes[i])});
    cell = enclose(cell, items.back().box);
  }
  if (items.empty()) return KdTree{{KdNode{}}, {}, {}};
  Builder builder;
  builder.settings = checked(settings, boxes.size());
  builder.tree.bounds = cell;
  build_node(builder, std::move(items), cell, 0);
  return std::move(builder.tree);
}

Hit kdtree_closest_hit(const KdTree& tree, const std::vector<Triangle>& triangles, const Ray& ray,
                       bool watertight, TraversalStats* stats) {
  Hit nearest;
  CellVisit cell;
  if (tree.nodes.empty() || !traceable(ray) || !clip_to_cell(ray, tree.bounds, &cell)) return nearest;
  TraversalStats count;
  std::array<CellVisit, kMaxDepth> stack;  // the far cells still to visit, the nearest on top
  int top = 0;
  for (;;) {
    ++count.nodes;
    if (is_interior(tree, cell.node)) {  // down towards the nearest leaf
      const Descent next = descend(tree, cell, ray);
      if (next.both && top < kMaxDepth) stack[static_cast<std::size_t>(top++)] = next.second;
      cell = next.first;
      continue;
    }
    test_leaf(tree, cell.node, triangles, ray, watertight, &nearest, &count);
    // The early exit: the cells on the stack lie beyond this one, each starting where the one pushed
    // after it ends, so once the nearest hit lies in this cell (t <= t1), every cell left starts
    // beyond it: they are skipped and the loop ends. Only "beyond by more than rounding" skips, so a
    // hit tied with one in the next cell is settled by the primitive index; and the above cell of a
    // ray lying in a plane, which starts where the below one does, is still visited.
    while (top > 0 && nearest.found() &&
           clearly_after(stack[static_cast<std::size_t>(top - 1)].t0, nearest.t))
      --top;
    if (top == 0) break;
    cell = stack[static_cast<std::size_t>(--top)];
  }
  if (stats) {
    stats->nodes += count.nodes;
    stats->primitives += count.primitives;
  }
  return nearest;
}

}  // namespace gfxlab::ray_tracing

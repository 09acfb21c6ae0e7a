// 13.2 — Constructive solid geometry: union, intersection, difference and the smooth union, when
// the result is still a distance, and the tree's value. Your code goes here; see
// framework/contracts/implicit.h for the contract.
#include <algorithm>

#include "contracts/implicit.h"

namespace gfxlab::implicit {

double csg_union(double a, double b) {
  return std::min(a, b);
}

double csg_intersection(double a, double b) {
  return std::max(a, b);
}

double csg_difference(double a, double b) {
  return std::max(a, -b);
}

double smooth_union(double a, double b, double k) {
  if (!(k > 0)) return std::min(a, b);
  const double h = std::clamp(0.5 + (b - a) / (2.0 * k), 0.0, 1.0);
  return (1.0 - h) * b + h * a - k * h * (1.0 - h);
}

DistanceKind distance_kind(Operation op, double a, double b, double k) {
  switch (op) {
    case Operation::SmoothUnion:
      if (std::abs(a - b) < k) return DistanceKind::Bound;
      [[fallthrough]];
    case Operation::Union:
      return csg_union(a, b) >= 0 ? DistanceKind::Exact : DistanceKind::Bound;
    case Operation::Intersection:
      return csg_intersection(a, b) <= 0 ? DistanceKind::Exact : DistanceKind::Bound;
    case Operation::Difference:
      return csg_difference(a, b) <= 0 ? DistanceKind::Exact : DistanceKind::Bound;
    case Operation::Primitive:
      break;
  }
  return DistanceKind::Exact;
}

double tree_distance(const CsgTree& tree, int node, const Vec3& p) {
  if (node < 0) return 1e30;
  const CsgNode& n = tree.nodes[static_cast<std::size_t>(node)];
  if (n.op == Operation::Primitive)
    return primitive_distance(tree.primitives[static_cast<std::size_t>(n.primitive)], p);
  const double a = tree_distance(tree, n.left, p);
  const double b = tree_distance(tree, n.right, p);
  switch (n.op) {
    case Operation::Union:
      return csg_union(a, b);
    case Operation::Intersection:
      return csg_intersection(a, b);
    case Operation::Difference:
      return csg_difference(a, b);
    case Operation::SmoothUnion:
      return smooth_union(a, b, n.smoothness);
    case Operation::Primitive:
      break;
  }
  return 1e30;
}

}  // namespace gfxlab::implicit

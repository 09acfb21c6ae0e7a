// 13.2 — Constructive solid geometry: union, intersection, difference and the smooth union, when
// the result is still a distance, and the tree's value. Your code goes here; see
// framework/contracts/implicit.h for the contract.
#include "contracts/implicit.h"

namespace gfxlab::implicit {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

double csg_union(double a, double b) {
  // TODO(13.2): the nearer of the two.
  (void)a, (void)b;
  return 0.0;
}

double csg_intersection(double a, double b) {
  // TODO(13.2): inside both.
  (void)a, (void)b;
  return 0.0;
}

double csg_difference(double a, double b) {
  // TODO(13.2): inside a and outside b.
  (void)a, (void)b;
  return 0.0;
}

double smooth_union(double a, double b, double k) {
  // TODO(13.2): the polynomial smooth minimum; k <= 0 is the plain union.
  (void)a, (void)b, (void)k;
  return 0.0;
}

DistanceKind distance_kind(Operation op, double a, double b, double k) {
  // TODO(13.2): Exact or Bound, by the contract's rule for each operation.
  (void)op, (void)a, (void)b, (void)k;
  return DistanceKind::Exact;
}

double tree_distance(const CsgTree& tree, int node, const Vec3& p) {
  // TODO(13.2): a leaf's primitive_distance, or the operation of its children's values; -1: 1e30.
  (void)tree, (void)node, (void)p;
  return 0.0;
}

}  // namespace gfxlab::implicit

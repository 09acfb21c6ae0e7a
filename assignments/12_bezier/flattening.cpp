// 12.2 — Flattening: the flatness test, adaptive subdivision and uniform sampling. Your code goes
// here; see framework/contracts/bezier.h for the contract.
#include <glm/geometric.hpp>

#include "contracts/bezier.h"

namespace gfxlab::bezier {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

double flatness(const ControlPolygon& control) {
  // TODO(12.2): the largest distance of a control point from the segment P_0 P_n (its nearest
  // point, clamped to the segment; P_0 itself when P_0 = P_n).
  (void)control;
  return 0.0;
}

std::vector<Vec3> flatten_adaptive(const ControlPolygon& control, double tolerance) {
  // TODO(12.2): recurse: a piece flat to the tolerance (or kMaxFlattenDepth deep) adds its first
  // point; any other is split by your subdivide at 1/2, left first. Then add P_n. Do not sample the
  // curve: the check compares your points with the subdivided polygons' end points.
  (void)control, (void)tolerance;
  return {};
}

std::vector<Vec3> flatten_uniform(const ControlPolygon& control, int segments) {
  // TODO(12.2): C(k / segments) for k = 0 .. segments, segments at least 1.
  (void)control, (void)segments;
  return {};
}

}  // namespace gfxlab::bezier

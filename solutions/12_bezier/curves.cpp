// 12.1 — Curves: de Casteljau's evaluation, the hodograph and subdivision. Your code goes here; see
// framework/contracts/bezier.h for the contract.
#include "contracts/bezier.h"

namespace gfxlab::bezier {

Vec3 de_casteljau(const ControlPolygon& control, double t) {
  if (control.empty()) return Vec3(0.0);
  ControlPolygon p = control;
  for (std::size_t r = 1; r < p.size(); ++r)
    for (std::size_t i = 0; i + r < p.size(); ++i) p[i] = (1.0 - t) * p[i] + t * p[i + 1];
  return p[0];
}

ControlPolygon hodograph(const ControlPolygon& control) {
  if (control.size() < 2) return {Vec3(0.0)};
  const double n = static_cast<double>(control.size() - 1);
  ControlPolygon q(control.size() - 1);
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = n * (control[i + 1] - control[i]);
  return q;
}

Split subdivide(const ControlPolygon& control, double t) {
  Split split;
  ControlPolygon p = control;
  const std::size_t count = p.size();
  split.left.resize(count);
  split.right.resize(count);
  for (std::size_t r = 0; r < count; ++r) {
    split.left[r] = p[0];
    split.right[count - 1 - r] = p[count - 1 - r];
    for (std::size_t i = 0; i + r + 1 < count; ++i) p[i] = (1.0 - t) * p[i] + t * p[i + 1];
  }
  return split;
}

}  // namespace gfxlab::bezier

// 12.1 — Curves: de Casteljau's evaluation, the hodograph and subdivision. Your code goes here; see
// framework/contracts/bezier.h for the contract.
#include "contracts/bezier.h"

namespace gfxlab::bezier {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

Vec3 de_casteljau(const ControlPolygon& control, double t) {
  // TODO(12.1): n rounds of (1 - t) P_i + t P_(i+1) on a copy of the control points; the first
  // point left is C(t). Not the power basis: the degree-30 check is to 1e-12.
  (void)control, (void)t;
  return Vec3(0.0);
}

ControlPolygon hodograph(const ControlPolygon& control) {
  // TODO(12.1): Q_i = n (P_(i+1) - P_i); a point or nothing gives {(0, 0, 0)}.
  (void)control;
  return {};
}

Split subdivide(const ControlPolygon& control, double t) {
  // TODO(12.1): run de Casteljau's rounds at t; left collects each round's first point, right each
  // round's last (from the end).
  (void)control, (void)t;
  return {};
}

}  // namespace gfxlab::bezier

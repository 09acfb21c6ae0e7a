#pragma once
// Module 12's references (the gfxlab_truth library: the grader and the student's tools link them,
// the check runner never does). Every evaluation is de Casteljau's in long double (64-bit
// significand, 11 bits more than double) and rounded once at the end: the "exact" side of every
// check and of the README's table. The power basis (Horner) is here too, as the unstable method the
// table sets beside it.

#include <cstddef>
#include <vector>

#include "contracts/bezier.h"
#include "modules/12_bezier/cases.h"

namespace gfxlab::bezier {

/// C(t) in long double.
Vec3 reference_point(const ControlPolygon& control, double t);
/// C'(t) in long double (n times the difference polygon's point).
Vec3 reference_derivative(const ControlPolygon& control, double t);
/// The two halves at t in long double.
Split reference_split(const ControlPolygon& control, double t);
/// The distance from each control point to the chord segment, the largest (long double).
double reference_flatness(const ControlPolygon& control);

/// The adaptive flattening by the contract's rule, the pieces split in long double, and how close
/// any piece's flatness came to the tolerance (relative: |flatness - tolerance| / tolerance), so a
/// check can choose tolerances no rounding could decide the other way.
struct ReferenceFlattening {
  std::vector<Vec3> points;
  double margin = 1e300;
};
ReferenceFlattening reference_flatten_adaptive(const ControlPolygon& control, double tolerance);

/// S(u, v), du, dv and the normal by the contract's rule (with its fallback), in long double.
PatchFrame reference_patch_frame(const Patch& patch, double u, double v);

/// The distance from `point` to the patch: the nearest surface point found from (u, v) = `start` by
/// damped Gauss-Newton steps (Levenberg-Marquardt, the domain clamped to [0, 1]^2), so that a
/// collapsed edge, where (u, v) stops meaning a place, does not matter.
double distance_to_patch(const Patch& patch, const Vec3& point, Vec2 start);

/// The uniform tessellation by the contract's rule (numbering and diagonals), each vertex by
/// reference_patch_frame: what 12.4's uniform checks expect, and the ground truth's picture.
PatchMesh reference_uniform(const Patch& patch, int rate);

/// edge_rate by its formula, M in long double.
int reference_edge_rate(const ControlPolygon& edge, double tolerance);

/// The adaptive tessellation's triangles by the contract's rule (rates, inner grid, stitched
/// trapezoids), written from the rule as the reference's own, with the reference's positions at
/// their corners, in canonical order (cases.h canonical_triangles).
std::vector<Corners> reference_adaptive_triangles(const Patch& patch, double tolerance);

/// The length of C on [a, b] (adaptive Gauss-Legendre in long double, to about 1e-15 relative).
double reference_arc_length(const ControlPolygon& control, double a, double b);
/// The parameters equally spaced by arc length, each to about 1e-13 (bisection on reference_arc_length).
std::vector<double> reference_arc_length_parameters(const ControlPolygon& control, int count);

/// The largest distance from the curve to `polyline` (the one-sided Hausdorff distance), measured
/// at max(4096, 16 segments) points of the curve, each against its nearest segment (a grid of cells
/// about a segment long finds it).
double curve_to_polyline_distance(const ControlPolygon& control, const std::vector<Vec3>& polyline);

/// The power-basis coefficients a_k of C(t) = sum_k a_k t^k, computed in double from the control
/// points (a_k = binom(n, k) sum_i (-1)^(k - i) binom(k, i) P_i), and Horner's evaluation of them:
/// the unstable method of the README's table.
std::vector<Vec3> power_basis(const ControlPolygon& control);
Vec3 horner(const std::vector<Vec3>& coefficients, double t);

}  // namespace gfxlab::bezier

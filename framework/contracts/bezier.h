#pragma once
// Module 12 — Bézier curves and patches: the student's functions and their rules.
//
// A Bézier curve of degree n is given by its control polygon P_0 .. P_n (n + 1 points):
//   C(t) = sum_i B_i^n(t) P_i,   B_i^n(t) = binom(n, i) t^i (1 - t)^(n - i),   t in [0, 1].
// The notes evaluate it by de Casteljau's construction, repeated linear interpolation:
//   P_i^0 = P_i,   P_i^r = (1 - t) P_i^(r-1) + t P_(i+1)^(r-1),   C(t) = P_0^n,
// which only ever forms convex combinations of the control points, and so is stable where the power
// basis (Horner on the expanded polynomial) is not: the module's README has the table to degree 30.
//
// A tensor-product patch of degree m x n has (m + 1)(n + 1) control points P_ij, i along u (0..m)
// and j along v (0..n):
//   S(u, v) = sum_i sum_j B_i^m(u) B_j^n(v) P_ij.
// Its normal is du x dv (normalised), du = dS/du and dv = dS/dv.
//
// Every function takes and returns points in double precision. Curves are 3D; a 2D scene's curves
// lie in z = 0 and are in window coordinates (pixels, origin bottom-left). Coordinates are finite;
// evaluation and subdivision (convex combinations) hold from 1e-300 to 1e300, the distances of
// flattening and tessellation (which square them) from 1e-150 to 1e150.

#include <array>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace gfxlab::bezier {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;

/// The control points of a curve, P_0 .. P_n: degree n = size() - 1.
using ControlPolygon = std::vector<Vec3>;

/// The highest degree a scene may give a curve or a patch (the checks go to it).
inline constexpr int kMaxDegree = 30;
/// Adaptive flattening (12.2) splits a piece no deeper than this: at most 2^16 segments a curve.
inline constexpr int kMaxFlattenDepth = 16;
/// The most segments a tessellation (12.4) puts along one parameter direction of a patch.
inline constexpr int kMaxRate = 128;

// ---- 12.1: curves -------------------------------------------------------------------------------

/// 12.1 — The point C(t) by de Casteljau's construction (above): n rounds of linear interpolation
/// with weights (1 - t) and t, in that form (not P + t (Q - P)), so that t = 0 gives P_0 and t = 1
/// gives P_n exactly. t outside [0, 1] extrapolates by the same rounds. A one-point polygon (degree
/// 0) gives that point; an empty one gives (0, 0, 0).
Vec3 de_casteljau(const ControlPolygon& control, double t);

/// 12.1 — The hodograph: the control polygon of the derivative C'(t), of degree n - 1, with
/// Q_i = n (P_(i+1) - P_i), i = 0 .. n - 1. A curve of degree 0 (or empty) gives the one point
/// (0, 0, 0): its derivative is zero.
ControlPolygon hodograph(const ControlPolygon& control);

/// The two halves of a curve split at t.
struct Split {
  ControlPolygon left;   ///< C on [0, t], reparametrised to [0, 1]: P_0^0, P_0^1, .., P_0^n
  ControlPolygon right;  ///< C on [t, 1]: P_0^n, P_1^(n-1), .., P_n^0
};

/// 12.1 — Subdivision at t: the left and right control polygons (both of degree n) are the two
/// edges of de Casteljau's triangle (Split's fields), so left's last point and right's first are the
/// same point, C(t). An empty polygon gives two empty ones.
Split subdivide(const ControlPolygon& control, double t);

// ---- 12.2: flattening ---------------------------------------------------------------------------

/// 12.2 — How far the curve can be from its chord: the largest distance of a control point from
/// the segment P_0 P_n (the distance to the nearest point of the segment, not of its line; when
/// P_0 = P_n, the distance to P_0). By the convex hull property the curve is no further from the
/// chord than this. 0 for fewer than three points.
double flatness(const ControlPolygon& control);

/// 12.2 — Adaptive flattening: the polyline from P_0 to P_n, by recursive subdivision at t = 1/2:
/// a piece whose flatness() is <= `tolerance`, or that is kMaxFlattenDepth splits deep, is one
/// segment (its chord); any other piece is split by subdivide(piece, 0.5) into two pieces, the left
/// first. The result lists each segment's start, the pieces in order, then the last piece's end
/// (P_n): the points are the subdivided control polygons' end points themselves, not points
/// evaluated afresh. A tolerance <= 0 (or NaN) splits to the depth limit. Fewer than two control
/// points give the polygon itself.
std::vector<Vec3> flatten_adaptive(const ControlPolygon& control, double tolerance);

/// 12.2 — Uniform flattening: `segments` + 1 points C(k / segments), k = 0 .. segments, by
/// de_casteljau. segments < 1 counts as 1.
std::vector<Vec3> flatten_uniform(const ControlPolygon& control, int segments);

// ---- 12.3: patches ------------------------------------------------------------------------------

/// A tensor-product Bézier patch of degree m x n.
struct Patch {
  int m = 3;                  ///< degree in u
  int n = 3;                  ///< degree in v
  std::vector<Vec3> control;  ///< (m + 1)(n + 1) points, P_ij at index i (n + 1) + j
  /// P_ij.
  const Vec3& at(int i, int j) const { return control[static_cast<std::size_t>(i * (n + 1) + j)]; }
};

/// A point of a patch with its tangent plane.
struct PatchFrame {
  Vec3 position{0.0};  ///< S(u, v)
  Vec3 du{0.0};        ///< dS/du
  Vec3 dv{0.0};        ///< dS/dv
  Vec3 normal{0.0};    ///< unit normal (below), or (0, 0, 0) where the patch has no tangent plane
};

/// 12.3 — S(u, v) by de Casteljau in u then v: each column j (P_0j .. P_mj) evaluated at u gives a
/// point Q_j, and the curve Q_0 .. Q_n evaluated at v is the point.
Vec3 patch_point(const Patch& patch, double u, double v);

/// 12.3 — The point, its partial derivatives and its normal:
///  - du: the columns' hodographs evaluated at u give D_j; du is the curve D_0 .. D_n at v;
///  - dv: the hodograph of Q_0 .. Q_n (patch_point's Q) at v;
///  - normal: normalize(du x dv), unless |du x dv| <= 1e-10 (|du|^2 + |dv|^2): the patch is
///    degenerate here (a corner or an edge where control points coincide, as at the teapot's lid
///    and bottom). Then the fallback, exact in the limit towards the degenerate edge: with the
///    mixed partial duv = the hodograph of D_0 .. D_n at v,
///      - when |dv| <= |du| (an edge u = const collapsed): n = du x duv, negated when u > 1/2;
///      - otherwise (an edge v = const collapsed): n = duv x dv, negated when v > 1/2;
///    normalised; and if that is still zero (|n|^2 <= 1e-30: no tangent plane at all), (0, 0, 0).
/// A patch of degree 0 in a direction has a zero derivative in it.
PatchFrame patch_frame(const Patch& patch, double u, double v);

// ---- 12.4: tessellation -------------------------------------------------------------------------

/// Triangles over a patch: each vertex with its (u, v), the patch's position and normal there.
struct PatchMesh {
  std::vector<Vec2> uvs;
  std::vector<Vec3> positions;                ///< patch_frame(u, v).position
  std::vector<Vec3> normals;                  ///< patch_frame(u, v).normal
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise in the (u, v) plane
};

/// 12.4 — Uniform tessellation at `rate` (clamped to [1, kMaxRate]): the (rate + 1)^2 vertices
/// (i / rate, j / rate), vertex index i (rate + 1) + j (i along u), each grid cell two triangles,
/// split along its diagonal from (i, j) to (i + 1, j + 1): {a, c, d} and {a, d, b} with
/// a = (i, j), b = (i, j + 1), c = (i + 1, j), d = (i + 1, j + 1).
PatchMesh tessellate_uniform(const Patch& patch, int rate);

/// 12.4 — The segments a curve needs for uniform flattening within `tolerance`: the chord error of
/// a segment of parameter length h is at most h^2 / 8 max |C''|, and |C''| <= n (n - 1) M with M the
/// largest |P_(i+2) - 2 P_(i+1) + P_i|; so k = ceil(sqrt(n (n - 1) M / (8 tolerance))), clamped to
/// [1, kMaxRate] (degree < 2: 1; tolerance <= 0 or NaN: kMaxRate). A polygon and its reverse get the
/// same rate, so two patches sharing an edge agree on it.
int edge_rate(const ControlPolygon& edge, double tolerance);

/// 12.4 — Adaptive, crack-free tessellation to `tolerance`:
///  - each edge's rate e is edge_rate of its boundary curve (u = 0: P_00 .. P_0n, u = 1: P_m0 .. P_mn,
///    v = 0: P_00 .. P_m0, v = 1: P_0n .. P_mn), and its vertices are at parameters k / e along it;
///  - the inner rate r is the largest of the four edges' and of edge_rate of every row and column;
///  - r = 1: the two triangles of the uniform rate 1; r >= 2: the inner grid (i / r, j / r),
///    1 <= i, j <= r - 1, as uniform cells, and each of the four trapezoids between an edge and the
///    inner grid's side facing it (corners joined along the diagonals) stitched as a strip: walking
///    both rows along the edge's direction, the next triangle takes the next point of the row whose
///    next parameter is smaller (the edge's on a tie).
/// Every vertex is shared where its (u, v) is the same (no vertex repeated). Neighbours that share
/// an edge's control points put the same vertices on it, whatever their inner rates: no cracks.
PatchMesh tessellate_adaptive(const Patch& patch, double tolerance);

// ---- 12.6: point clouds -------------------------------------------------------------------------

/// 12.6 — Parameters t_0 = 0 < .. < t_(count-1) = 1 of `count` points equally spaced along the
/// curve by arc length: s(t_k) = k / (count - 1) L, with s(t) the length of C on [0, t] (the integral
/// of |C'|) and L = s(1); each t_k within 1e-7 of the exact parameter. (Uniform in parameter is
/// t_k = k / (count - 1): the difference is the point of the task.) count < 2 gives {0}; a curve of
/// zero length gives the uniform parameters.
std::vector<double> arc_length_parameters(const ControlPolygon& control, int count);

}  // namespace gfxlab::bezier

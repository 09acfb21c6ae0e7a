#pragma once
// Module 13 — Implicit surfaces: the student's functions and their rules.
//
// An implicit surface is the set of points where a function is zero: f(p) = 0, f < 0 inside and
// f > 0 outside (the notes' sphere f = x^2 + y^2 + z^2 - 1). A signed distance function (SDF) is the
// one whose value is the distance to the surface, negative inside; then |grad f| = 1 wherever it is
// differentiable, and f is 1-Lipschitz: |f(p) - f(q)| <= |p - q|. Inside or outside is one
// evaluation; finding the surface takes either a march along a ray (sphere tracing: 13.3) or a grid
// of samples (marching cubes: 13.4).
//
// Every function here works in double precision. Coordinates are finite and within 1e6 of the
// origin; no function may return NaN for finite input.
//
// The GL version (13.5) is your implicit.glsl: the same functions in GLSL (float), put after the
// framework's implicit_given.glsl and module 05's lighting.glsl into the framework's shaders (a
// fragment shader that traces one camera ray a pixel, and a vertex shader the checks read back by
// transform feedback). So it holds functions only: no main, no in, no out. The prelude declares
//   uniforms: int u_primitive_count; int u_shape[MAX_PRIMITIVES]; vec3 u_center[], u_size[],
//     u_end[]; float u_radius[], u_minor[], u_twist[], u_displace[], u_frequency[] (a Primitive's
//     fields, below: u_size is the box's half_size, the plane's normal or the capsule's end_a, u_end
//     the capsule's end_b, u_radius also the torus' major radius and the plane's offset);
//     int u_program_length; int u_program[MAX_PROGRAM]; float u_smoothness[MAX_PROGRAM] (the tree
//     in postfix order, each entry op + 8 * primitive: the framework's postfix_program());
//     float u_tolerance, u_safety; int u_max_steps (MarchSettings); float u_shadow_k,
//     u_shadow_t_min; int u_shadow_steps (soft_shadow's k, t_min and max_steps);
//   defines: MAX_PRIMITIVES 16, MAX_PROGRAM 32, STACK_SIZE 16, the codes SHAPE_SPHERE 0 ..
//     SHAPE_CAPSULE 4 (Shape's order), OP_PRIMITIVE 0 .. OP_SMOOTH_UNION 4 (Operation's) and
//     STATUS_HIT 0 .. STATUS_STEP_LIMIT 3 (MarchStatus's);
//   given: float scene_distance(vec3 p), which counts the evaluation and returns your
//     tree_distance(p) (the framework's count of your march's steps), and the helpers
//     vec3 twisted(vec3 p, float rate) and float displacement(vec3 p, float amplitude, float
//     frequency), as the C++ ones.
// You write, as the C++ ones below (same rules, in float): sphere_distance, box_distance,
// torus_distance, plane_distance, capsule_distance, primitive_distance(int i, vec3 p),
// csg_union, csg_intersection, csg_difference, smooth_union, float tree_distance(vec3 p) (the
// postfix program on a stack of STACK_SIZE floats: a primitive pushes its value, an operation pops
// b then a and pushes its result; the value is what is left, 1e30 for an empty program),
// vec4 sphere_trace(vec3 origin, vec3 direction, float t_min, float t_max) (t, steps, status, 0;
// every evaluation through scene_distance), vec3 scene_gradient(vec3 p, float h) (central
// differences through scene_distance) and float soft_shadow(vec3 point, vec3 to_light, float t_max)
// (with the uniforms' k, t_min and steps).

#include <array>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

namespace gfxlab::implicit {

using Vec3 = glm::dvec3;

/// A function of space: a distance function or a bound on one. The framework hands the march its
/// functions as an Sdf that counts its evaluations (the march's steps are counted, not reported).
using Sdf = std::function<double(const Vec3&)>;

// ---- 13.1: signed distance functions ------------------------------------------------------------
// Each shape is centred at the origin (Primitive moves it); each function is the exact signed
// distance (Inigo Quilez's formulas are these).

/// 13.1 — The sphere of `radius` about the origin: |p| - radius.
double sphere_distance(const Vec3& p, double radius);

/// 13.1 — The box with corners -half_size and +half_size: with q = |p| - half_size (per axis),
/// |max(q, 0)| + min(max(q.x, q.y, q.z), 0): exact outside (the nearest point of the box) and inside
/// (the nearest face).
double box_distance(const Vec3& p, const Vec3& half_size);

/// 13.1 — The torus about the y axis: the circle of radius `major` in the plane y = 0, thickened by
/// `minor`: |(|p.xz| - major, p.y)| - minor.
double torus_distance(const Vec3& p, double major, double minor);

/// 13.1 — The half-space below the plane dot(normal, p) = offset (`normal` unit, pointing out):
/// dot(p, normal) - offset.
double plane_distance(const Vec3& p, const Vec3& normal, double offset);

/// 13.1 — The capsule: the points within `radius` of the segment a b. With h = clamp(dot(p - a,
/// b - a) / dot(b - a, b - a), 0, 1) (h = 0 when a = b): |p - a - h (b - a)| - radius.
double capsule_distance(const Vec3& p, const Vec3& a, const Vec3& b, double radius);

/// The five shapes, in the order of the GLSL codes SHAPE_SPHERE .. SHAPE_CAPSULE.
enum class Shape { Sphere = 0, Box = 1, Torus = 2, Plane = 3, Capsule = 4 };

/// One shape placed in the scene, with the two changes that make its function no longer a distance.
struct Primitive {
  Shape shape = Shape::Sphere;
  Vec3 center{0.0};             ///< the shape's origin in the scene (the capsule's ends are its own)
  Vec3 half_size{0.5};          ///< box
  Vec3 normal{0.0, 1.0, 0.0};   ///< plane: unit
  Vec3 end_a{0.0}, end_b{0.0};  ///< capsule: the segment's ends, relative to center
  double radius = 0.5;          ///< sphere, capsule; the torus' major radius; the plane's offset
  double minor = 0.25;          ///< torus
  double twist = 0;             ///< radians per unit of height: the point turned about y (below)
  double displace = 0;          ///< amplitude of the displacement added (below)
  double frequency = 0;         ///< its frequency
};

/// The point a twisted shape is evaluated at: q = p turned about the y axis by the angle
/// rate * p.y (q.x = c p.x - s p.z, q.z = s p.x + c p.z, q.y = p.y, c = cos, s = sin). Given.
Vec3 twisted(const Vec3& p, double rate);

/// The displacement amplitude * sin(frequency x) sin(frequency y) sin(frequency z). Given.
double displacement(const Vec3& p, double amplitude, double frequency);

/// 13.1 — The primitive's value at p: with q = p - center, and q = twisted(q, twist) when twist is
/// not 0, the shape's function at q (its own fields: the capsule's ends end_a and end_b), plus
/// displacement(q, displace, frequency) when displace is not 0. Twisted or displaced, this is only
/// a bound-free function: lipschitz_bound() says by how much it can overstate the distance.
double primitive_distance(const Primitive& primitive, const Vec3& p);

/// 13.1 — The analytic gradient of the undisplaced, untwisted shape's distance at p (its length 1
/// wherever it is defined), for its normals:
///  - sphere: q / |q| with q = p - center; (0, 1, 0) at the centre;
///  - box: outside, max(q', 0) / |max(q', 0)| with q' = |q| - half_size, each component given the
///    sign of q's; inside, the axis of the largest q' component (ties to the lower axis), signed as
///    q (q = 0: +);
///  - torus: with w the unit vector of q.xz ((1, 0) at the axis) and r = (|q.xz| - major, q.y),
///    (w.x r.x, r.y, w.y r.x) / |r|; (w.x, 0, w.y) where |r| = 0;
///  - plane: normal;
///  - capsule: the unit vector from the segment's nearest point to q; (0, 1, 0) on the segment.
Vec3 primitive_gradient(const Primitive& primitive, const Vec3& p);

/// 13.1 — The gradient by central differences: component k is (f(p + h e_k) - f(p - h e_k)) / (2 h),
/// six evaluations, x then y then z, + before -. Its error is O(h^2); h too small meets rounding.
Vec3 central_difference_gradient(const Sdf& f, const Vec3& p, double h);

// ---- 13.2: constructive solid geometry ----------------------------------------------------------

/// The tree's nodes, in the order of the GLSL codes OP_PRIMITIVE .. OP_SMOOTH_UNION.
enum class Operation { Primitive = 0, Union = 1, Intersection = 2, Difference = 3, SmoothUnion = 4 };

/// 13.2 — Union: min(a, b).
double csg_union(double a, double b);
/// 13.2 — Intersection: max(a, b).
double csg_intersection(double a, double b);
/// 13.2 — Difference, a minus b: max(a, -b).
double csg_difference(double a, double b);
/// 13.2 — The polynomial smooth minimum of width k: h = clamp(1/2 + (b - a) / (2 k), 0, 1),
/// (1 - h) b + h a - k h (1 - h). Equal to min(a, b) where |a - b| >= k; never above it. k <= 0
/// gives min(a, b).
double smooth_union(double a, double b, double k);

/// Whether a combined value is the distance itself or only a bound on it.
enum class DistanceKind {
  Exact = 0,  ///< the distance to the combined surface
  Bound = 1,  ///< |value| <= the distance, with the right sign: safe to march by, not exact
};

/// 13.2 — The rule, for exact distances a and b of two shapes combined by `op` (not Primitive):
///  - union: Exact where the result is >= 0 (outside both: the nearer shape is the nearest surface);
///    inside, Bound (part of each surface is buried in the other);
///  - intersection and difference: Exact where the result is <= 0; outside, Bound;
///  - smooth union: where |a - b| >= k it is the union, the union's rule; elsewhere Bound (the
///    blend moves the surface: the value is below both distances).
DistanceKind distance_kind(Operation op, double a, double b, double k);

/// One node of a CSG tree: a primitive leaf, or an operation on two children.
struct CsgNode {
  Operation op = Operation::Primitive;
  int primitive = -1;  ///< a leaf's index into CsgTree::primitives
  int left = -1;       ///< an operation's children (node indices); difference is left - right
  int right = -1;
  double smoothness = 0;  ///< smooth union's k
};

/// A scene's function: its primitives and the tree combining them.
struct CsgTree {
  std::vector<Primitive> primitives;
  std::vector<CsgNode> nodes;
  int root = -1;  ///< the top node; -1: an empty scene (everywhere 1e30, outside)
};

/// 13.2 — The tree's value at p, by recursion from `node`: a leaf is its primitive_distance, an
/// operation combines its children's values with the functions above. node -1 gives 1e30.
double tree_distance(const CsgTree& tree, int node, const Vec3& p);

// ---- 13.3: sphere tracing -----------------------------------------------------------------------

/// origin + t direction, t in [t_min, t_max]; direction unit.
struct Ray {
  Vec3 origin{0.0};
  Vec3 direction{0.0, 0.0, -1.0};
  double t_min = 0;
  double t_max = 100;
};

/// The march's knobs.
struct MarchSettings {
  double tolerance = 1e-4;  ///< a hit where the value is below this
  int max_steps = 256;      ///< the most evaluations of f
  double safety = 1.0;      ///< each step is safety * f: 1 / L for a function L-Lipschitz (<= 1)
};

/// How a march ended, in the order of the GLSL codes STATUS_HIT .. STATUS_STEP_LIMIT.
enum class MarchStatus { Hit = 0, Miss = 1, Inside = 2, StepLimit = 3 };

/// A march's result.
struct MarchResult {
  MarchStatus status = MarchStatus::Miss;
  double t = 0;   ///< the hit's t (Hit), t_min (Inside), where it stopped (Miss, StepLimit)
  int steps = 0;  ///< the evaluations of f it made
};

/// 13.3 — Sphere tracing: t = t_min; then up to max_steps times: d = f(origin + t direction); on
/// the first step d < 0 is Inside (t = t_min: the ray starts in a shape); d < tolerance is a Hit at
/// t; else t += safety * d, and t > t_max is a Miss. All max_steps taken is StepLimit, t where it
/// stopped. f's value at the start is never skipped: every step is one evaluation.
MarchResult sphere_trace(const Sdf& f, const Ray& ray, const MarchSettings& settings);

/// 13.3 — The soft shadow factor towards a light (Quilez's penumbra): res = 1, t = t_min; then up to
/// max_steps times: h = f(point + t to_light); h < 1e-6 returns 0 (blocked); res = min(res, k h / t);
/// t += h; t >= t_max stops. Returns clamp(res, 0, 1). `to_light` unit; a larger k, a harder shadow.
double soft_shadow(const Sdf& f, const Vec3& point, const Vec3& to_light, double t_min, double t_max,
                   double k, int max_steps);

// ---- 13.4: marching cubes -----------------------------------------------------------------------

/// Samples of a function on a regular grid: value (x, y, z) at origin + (x, y, z) * spacing, stored
/// at index x + nx (y + ny z).
struct Grid {
  Vec3 origin{0.0};
  Vec3 spacing{1.0};
  int nx = 0, ny = 0, nz = 0;
  std::vector<double> values;
  double at(int x, int y, int z) const { return values[static_cast<std::size_t>(x + nx * (y + ny * z))]; }
  Vec3 point(int x, int y, int z) const { return origin + Vec3(x, y, z) * spacing; }
};

/// 13.4 — f sampled at n points along each axis from lo to hi (spacing (hi - lo) / (n - 1); n >= 2,
/// every value evaluated, none skipped).
Grid sample_grid(const Sdf& f, const Vec3& lo, const Vec3& hi, int n);

/// A corner is inside when its value is < iso; a value exactly iso is outside (so no vertex is
/// made twice at a sample). An edge with one corner inside and one outside is crossed.

/// 13.4 — Where the surface crosses the edge from a (value fa) to b (value fb): a + s (b - a) with
/// s = (iso - fa) / (fb - fa) clamped to [0, 1] (s = 1/2 when fa = fb).
Vec3 edge_crossing(const Vec3& a, const Vec3& b, double fa, double fb, double iso);

/// A cube's corners: corner c is at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1).
/// Its 12 edges, as pairs of corners: 0-3 along x, 4-7 along y, 8-11 along z.
inline constexpr std::array<std::array<int, 2>, 12> kCubeEdges = {
    {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

/// One face of the cube: its corners counter-clockwise seen from outside the cube, and its edges,
/// edge k joining corners k and k + 1 (mod 4).
struct CubeFace {
  std::array<int, 4> corners;
  std::array<int, 4> edges;
};

/// The six faces: -x, +x, -y, +y, -z, +z.
inline constexpr std::array<CubeFace, 6> kCubeFaces = {{{{0, 4, 6, 2}, {8, 6, 10, 4}},
                                                        {{1, 3, 7, 5}, {5, 11, 7, 9}},
                                                        {{0, 1, 5, 4}, {0, 9, 2, 8}},
                                                        {{2, 6, 7, 3}, {10, 3, 11, 1}},
                                                        {{0, 2, 3, 1}, {4, 1, 5, 0}},
                                                        {{4, 5, 7, 6}, {2, 7, 3, 6}}}};

/// A piece of the iso-line on a face: from one of the face's edges to another (face edge numbers).
struct FaceSegment {
  int from = -1, to = -1;
};

/// 13.4 — Marching squares on one face: `values` at the face's corners in its order (CubeFace), the
/// segments of the iso-line, 0, 1 or 2. Each goes from edge `from` to edge `to` with the inside
/// corners (< iso) on its right, walking seen from outside the cube, so that segments chain into
/// loops around the cube and the loops' triangles face outwards (towards larger values).
/// Two diagonal corners inside and the other two outside is the ambiguous face; the asymptotic
/// decider settles it: the bilinear interpolant's saddle value s = (v0 v2 - v1 v3) / (v0 + v2 - v1 -
/// v3) (the denominator is never 0 here); s < iso joins the inside corners (two segments, each
/// cutting one outside corner off), otherwise they are apart (each segment cuts off an inside
/// corner). The two cubes sharing the face see the same four values, so they agree: no crack.
/// Segments are listed by their `from` edge, smaller first.
std::vector<FaceSegment> face_contour(const std::array<double, 4>& values, double iso);

/// A triangle mesh: vertices and counter-clockwise triangles (seen from outside).
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// 13.4 — Marching cubes with face_contour's faces: for each cube (x fastest, then y, then z), its
/// six faces' segments, turned into cube edges (kCubeFaces) and chained end to start into closed
/// loops, each loop started at its smallest cube edge. A loop of k <= kFanLimit vertices is a fan
/// from its first vertex: k - 2 triangles (v0, v_i, v_(i+1)), i = 1 .. k - 2. A longer loop is a fan
/// from a new vertex at its vertices' mean: k triangles (c, v_i, v_(i+1 mod k)), i = 0 .. k - 1
/// (a fan from a vertex of a loop that long can run a triangle edge across a cube face, where the
/// neighbour's triangles meet it: an edge of four triangles). A vertex is made once for each crossed
/// grid edge, at edge_crossing, and shared by every triangle on that edge, so the mesh of a surface
/// that does not reach the grid's boundary is closed: every edge in exactly two triangles.
inline constexpr std::size_t kFanLimit = 5;
TriangleMesh marching_cubes(const Grid& grid, double iso);

}  // namespace gfxlab::implicit

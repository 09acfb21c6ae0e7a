#pragma once
// Module 09 — Ray tracing and spatial acceleration. The student's contract: the functions declared
// here are the ones you write, in assignments/09_ray_tracing/ (C++ for the CPU version), together
// with the GL version's fragment shader ray_tracing.frag in the same folder. Do not change this file.
//
// Conventions (the CPU and the GL version follow the same ones):
//  - World space is the rasterizing modules' (right-handed, y up); a pixel (i, j) has its centre at
//    (i + 0.5, j + 0.5) with j counted from the bottom row, as in every module.
//  - A ray is origin + t direction for t in the open interval (t_min, t_max). Directions need not be
//    unit (t is in units of the direction); camera rays have unit directions.
//  - A ray with a NaN or zero direction, or a NaN origin, hits nothing. No function may return NaN
//    or infinity for finite input, nor read outside its arrays.
//  - Triangles are hit from either side. A hit is reported with t and the barycentric weights b1 of
//    corner b and b2 of corner c: point = (1 - b1 - b2) a + b1 b + b2 c.
//  - The nearest hit is the one with the smallest t; between two hits at the same t the one with the
//    smaller primitive index wins, so every acceleration structure gives the same hit as brute force.
//
// The GL version (09.7, your ray_tracing.frag, #version 330 core; the framework's vertex shader draws
// one triangle over the viewport): each fragment traces the camera ray through gl_FragCoord.xy (as
// camera_ray) through the flattened BVH with a fixed-size stack, and shades it as trace() does, the
// mirror bounces as a loop (GLSL has no recursion). The framework's prelude ray_tracing_given.glsl
// (shaders/09_ray_tracing/) comes after the #version line and the defines, before your file, in both
// stages (so it has no output and no main): it declares the uniforms below, kInfinity, SurfaceHit,
// the checked reads node_lo(i), node_hi(i), node_first(i), node_count(i), triangle_corner(i, k),
// triangle_normal(i, k), triangle_material(i) and material_kd / _ks / _shininess /
// _reflectivity(m), light_sample(...) (as the C++ one) and framework_color(c). Your file declares
// `layout(location = 0) out vec4 frag_color` and ends with the given main():
// frag_color = framework_color(trace_pixel(gl_FragCoord.xy)). With CHECKED_READS 1 a read outside
// its buffer returns zeros and the pixel turns magenta; every node_lo call counts one box tested
// (NODES_VIEW 1 shows the count instead of the colour: the heat map).
//   buffer textures (samplerBuffer, RGBA32F): u_nodes, two texels a node: (lo, first), (hi, count);
//     u_triangles, three a triangle, in BVH order (a leaf's triangles are first .. first + count - 1):
//     (corner a, material), (corner b, 0), (corner c, 0); u_normals, three a triangle: the corners'
//     unit normals; u_materials, two a material: (kd, reflectivity), (ks, shininess).
//   uniforms: vec3 u_eye, u_forward, u_right, u_up; bool u_orthographic; float u_tan_half_fov_y,
//     u_half_height, u_near; vec2 u_size (width, height); int u_node_count, u_triangle_count,
//     u_material_count; int u_sphere_count; vec4 u_spheres[MAX_SPHERES] (centre, radius);
//     int u_sphere_material[]; int u_plane_count; vec3 u_plane_point[MAX_PLANES], u_plane_normal[];
//     int u_plane_material[]; the lights as module 05's (u_light_count, u_light_type[], ...);
//     vec3 u_background; int u_max_depth (at most 16), u_guard (SelfIntersection); float u_epsilon;
//     bool u_watertight.
//   defines: MAX_SPHERES 8, MAX_PLANES 4, MAX_LIGHTS 8, STACK_SIZE 64, CHECKED_READS 0 or 1,
//     NODES_VIEW 0 or 1.
//   you write: vec3 trace_pixel(vec2 window_position) (the colour, clamped to [0, 1]). A triangle's
//     index for the tie rule is its place in u_triangles (BVH order). Follow the tree: the buffers
//     hold nodes and triangles that only a traversal ignoring the boxes reaches (the framework's
//     guard against a shader that tests every triangle or every leaf).
//
// The acceleration structures (09.3-09.5) hold primitive indices, not triangles: a build sees one
// bounding box per primitive, and a traversal calls the triangle test on the indices of each leaf
// it reaches. Both are flattened into arrays (the GL version reads the BVH from a buffer texture).

#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/lights.h"

namespace gfxlab::ray_tracing {

inline constexpr float kInfinity = std::numeric_limits<float>::infinity();

/// origin + t direction, t in (t_min, t_max).
struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};
  float t_min = 0.0f;
  float t_max = kInfinity;
};

/// The camera as rays see it: the rasterizing modules' look-at camera (scene/camera.h), with its
/// frame computed by the framework. forward, right and up are unit and orthogonal.
struct RayCamera {
  glm::vec3 eye{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  ///< towards the target
  glm::vec3 right{1.0f, 0.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  bool orthographic = false;
  float tan_half_fov_y = 0.41421356f;  ///< perspective: tan(fov_y / 2)
  float half_height = 1.0f;            ///< orthographic: half the view volume's height
  float near_plane = 0.1f;             ///< camera rays start here (t_min, along forward)
};

/// 09.1 — The camera ray through window position (x, y) of a width x height image (a pixel centre
/// is (i + 0.5, j + 0.5)). With s = 2 x / width - 1 and r = 2 y / height - 1 (both in [-1, 1]) and
/// aspect = width / height:
///  - perspective: origin = eye, direction = normalize(forward + s aspect tan_half_fov_y right +
///    r tan_half_fov_y up), t_min = near_plane / dot(direction, forward), t_max = infinity;
///  - orthographic: origin = eye + s aspect half_height right + r half_height up, direction =
///    forward, t_min = near_plane, t_max = infinity.
/// So a ray-traced pixel sees what the rasterizer's pixel centre sees.
Ray camera_ray(const RayCamera& camera, float x, float y, int width, int height);

/// A hit on one primitive.
struct Hit {
  float t = kInfinity;
  float b1 = 0.0f, b2 = 0.0f;  ///< triangles: the barycentric weights of corners b and c
  int primitive = -1;          ///< -1: no hit
  bool found() const { return primitive >= 0; }
};

/// 09.2 — The plane through `point` with normal `normal` (any length, nonzero): the t of the hit in
/// (t_min, t_max), or kInfinity. A ray parallel to the plane (|dot(direction, normal)| <= 1e-12
/// |direction| |normal|) misses, also when it lies in the plane.
float intersect_plane(const Ray& ray, glm::vec3 point, glm::vec3 normal);

/// 09.2 — The sphere at `center` with radius `radius` > 0: the smallest root t of
/// |origin + t direction - center|^2 = radius^2 in (t_min, t_max), or kInfinity. With oc = origin -
/// center, a = d.d, b' = d.oc and c = oc.oc - r^2, solve it the numerically stable way (Ray Tracing
/// Gems, ch. 7): the discriminant as a (r^2 - |oc - (b'/a) d|^2) (not b'^2 - a c, which cancels
/// when the sphere is small and far), q = -(b' + sign(b') sqrt(discriminant)), the roots c / q and
/// q / a (no cancellation in either). A negative discriminant misses; from inside the sphere the
/// far root is the hit.
float intersect_sphere(const Ray& ray, glm::vec3 center, float radius);

/// The result of a ray-triangle test.
struct TriangleHit {
  bool hit = false;
  float t = kInfinity;
  float b1 = 0.0f, b2 = 0.0f;
};

/// 09.2 — Möller-Trumbore: the hit of `ray` on triangle (a, b, c) with t in (t_min, t_max), either
/// face. With e1 = b - a, e2 = c - a, p = d x e2 and det = e1.p: a miss when |det| <= 1e-12 (parallel
/// or degenerate); else b1 = (o - a).p / det, q = (o - a) x e1, b2 = d.q / det, t = e2.q / det, and a
/// hit when b1 >= 0, b2 >= 0, b1 + b2 <= 1. Edges count, so a ray exactly through a shared edge may
/// hit both triangles or, after rounding, neither (a leak: what 09.2's watertight test cures).
TriangleHit intersect_triangle(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c);

/// 09.2 — The watertight test (Woop, Benthin and Wald, JCGT 2013): the ray's dominant axis kz (the
/// largest |direction| component; ties to the lower axis), kx = (kz + 1) % 3, ky = (kx + 1) % 3,
/// swapped when direction[kz] < 0 to keep the winding; shear constants Sx = d[kx] / d[kz], Sy =
/// d[ky] / d[kz], Sz = 1 / d[kz]; the corners relative to the origin, sheared: A = (a - o)[kx] - Sx
/// (a - o)[kz], ... ; the scaled barycentrics U = Cx By - Cy Bx, V = Ax Cy - Ay Cx, W = Bx Ay - By Ax,
/// each recomputed in double when it is exactly 0; a miss when U, V, W have mixed signs (zero counts
/// as either sign) or det = U + V + W is 0; t = (U Az + V Bz + W Cz) Sz / det with Az = Sz (a - o)[kz]
/// ..., then b1 = V / det, b2 = W / det. Rays through a shared edge or vertex of a closed mesh hit at
/// least one of its triangles: no leaks.
TriangleHit intersect_triangle_watertight(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c);

/// An axis-aligned box; the empty box has lo = +infinity, hi = -infinity.
struct Aabb {
  glm::vec3 lo{kInfinity};
  glm::vec3 hi{-kInfinity};
};

/// One node of a flattened BVH, in depth-first order. count > 0: a leaf holding the primitives
/// Bvh::order[first .. first + count). count == 0: an interior node whose first child is the next
/// node (this index + 1) and whose second child is nodes[first]; `axis` is the axis it split.
struct BvhNode {
  Aabb bounds;
  int first = 0;
  int count = 0;
  int axis = 0;
};

/// The deepest a BVH may be (the root at depth 0): a node at this depth is a leaf, so a traversal
/// stack of kMaxBvhDepth + 1 entries always suffices (the GL version's STACK_SIZE is 64).
inline constexpr int kMaxBvhDepth = 48;

/// How far past the nearest hit so far (relative, about 8 float steps) a traversal still enters a
/// box or cell: a triangle at the same t in a box whose entry rounded up is still found.
inline constexpr float kTieRoom = 1e-6f;

/// A flattened bounding volume hierarchy: nodes[0] is the root (no nodes for zero primitives).
struct Bvh {
  std::vector<BvhNode> nodes;
  std::vector<int> order;  ///< the primitive indices, each exactly once, grouped by leaf
};

/// How a BVH node is split.
enum class BvhSplit {
  Median = 0,  ///< at the median centroid along the axis where the centroids spread most
  Sah = 1,     ///< binned surface area heuristic (below)
};

/// The BVH builder's knobs.
struct BvhSettings {
  BvhSplit split = BvhSplit::Sah;
  int bins = 16;                ///< SAH: bins along each axis, 2 .. 64
  int max_leaf = 4;             ///< a node with at most this many primitives is a leaf (>= 1)
  float traversal_cost = 1.0f;  ///< SAH: the cost of visiting a node, against one primitive test
};

/// The union of two boxes. Given (not a task).
Aabb enclose(const Aabb& a, const Aabb& b);
/// The box around one point added. Given.
Aabb enclose(const Aabb& a, glm::vec3 p);
/// 2 (xy + yz + zx) of the box's extent; 0 for the empty box. Given.
float surface_area(const Aabb& box);
/// The box's centre. Given.
glm::vec3 centroid(const Aabb& box);

/// 09.3 — Builds a BVH over primitives with bounding boxes `boxes` (primitive i's box is boxes[i]),
/// recursively from the root, the nodes written depth first as BvhNode says. A node with at most
/// max_leaf primitives, whose centroids all coincide, or at depth kMaxBvhDepth is a leaf. Otherwise:
///  - Median: split along the axis of the centroids' largest extent at the median (the first
///    n / 2 primitives in centroid order along it go to the first child);
///  - Sah: for each axis with nonzero centroid extent, `bins` equal bins over the centroid bounds;
///    for each of the bins - 1 planes between bins, cost = traversal_cost + (A_left N_left +
///    A_right N_right) / A_node (A: surface areas of the children's boxes); take the cheapest plane
///    of all axes; make a leaf instead when that cost is not below N (the cost of testing every
///    primitive) and N <= 4 max_leaf. A plane that leaves one side empty is skipped; if every plane
///    does, split at the median as above.
/// Zero primitives give no nodes; a million coincident ones a tree that ends (a leaf of all of them).
Bvh build_bvh(const std::vector<Aabb>& boxes, const BvhSettings& settings);

/// What a traversal did, summed over the rays traced (for the sweep and the heat map).
struct TraversalStats {
  std::uint64_t nodes = 0;       ///< nodes whose box was tested
  std::uint64_t primitives = 0;  ///< primitive tests (triangle tests)
};

/// A triangle, by its corners.
struct Triangle {
  glm::vec3 a{0.0f}, b{0.0f}, c{0.0f};
};

/// 09.4 — The slab test: whether `ray` meets `box` for some t in (ray.t_min, t_max); `inverse` is
/// 1 / ray.direction per component (infinite for a zero component). Writes the entry t (clamped to
/// t_min) to *t_entry when it does. NaN from 0 * infinity (a ray in a slab's plane) must not make a
/// hit or a miss by accident: treat the slab as containing the ray when the origin is inside it.
bool intersect_box(const Ray& ray, glm::vec3 inverse, const Aabb& box, float t_max, float* t_entry);

/// 09.4 — The nearest hit of `ray` among `triangles` through `bvh`: from the root, test a node's box
/// (skip it when it is missed or entered beyond the nearest hit so far, by more than kTieRoom
/// relative: the slab test's rounding must not lose a tie at a shared edge), test a leaf's triangles
/// (`watertight`: intersect_triangle_watertight, else intersect_triangle) and shrink t_max to each
/// hit; visit an interior node's nearer child first (the one whose box the ray enters first) and keep
/// the other on a stack. Ties in t go to the smaller primitive index (see the top). `stats` (may be
/// null) counts boxes tested and triangles tested.
Hit bvh_closest_hit(const Bvh& bvh, const std::vector<Triangle>& triangles, const Ray& ray, bool watertight,
                    TraversalStats* stats);

/// 09.4 — Whether any triangle is hit with t in (t_min, t_max) (shadow rays): stops at the first.
bool bvh_any_hit(const Bvh& bvh, const std::vector<Triangle>& triangles, const Ray& ray, bool watertight,
                 TraversalStats* stats);

/// One node of a flattened k-d tree, depth first. axis 0-2: an interior node splitting at `split`
/// along that axis, its below child (coordinates < split) the next node and its above child
/// nodes[first]. axis 3: a leaf holding KdTree::indices[first .. first + count) (a primitive that
/// straddles a split plane is in both children).
struct KdNode {
  int axis = 3;
  float split = 0.0f;
  int first = 0;
  int count = 0;
};

/// A flattened k-d tree over primitives: nodes[0] is the root, whose cell is `bounds`.
struct KdTree {
  std::vector<KdNode> nodes;
  std::vector<int> indices;
  Aabb bounds;
};

/// The k-d tree builder's knobs (the SAH of Wald and Havran 2006, binned).
struct KdSettings {
  int bins = 32;                ///< candidate planes a node tries along each axis: the bin edges
  int max_leaf = 2;             ///< a node with at most this many primitives is a leaf
  int max_depth = 0;            ///< 0: 8 + 1.3 log2(N), rounded down
  float traversal_cost = 1.0f;  ///< against one primitive test
  float empty_bonus = 0.2f;     ///< the cost is multiplied by (1 - empty_bonus) when a side is empty
};

/// 09.5 — Builds a k-d tree over `boxes`: recursively from the cell of all boxes, split where the
/// SAH cost traversal_cost + (1 - bonus) (A_below N_below + A_above N_above) / A_cell is lowest among
/// `bins` - 1 equally spaced planes per axis inside the cell (N: primitives whose box, clipped to the
/// cell, reaches each side; a box lying in the plane goes to the below side only); a leaf when N <=
/// max_leaf, the depth reaches max_depth, or no plane costs less than N. A plane that keeps all N
/// primitives on one side (and copies some to the other) is skipped: on flat geometry it would cut
/// slivers until max_depth. A tree for zero primitives is one empty leaf.
KdTree build_kdtree(const std::vector<Aabb>& boxes, const KdSettings& settings);

/// 09.5 — The nearest hit through the k-d tree: clip the ray to the root cell, then front-to-back:
/// at an interior node with the ray's t range [t0, t1] and the plane's t_split, visit only the near
/// child when t_split > t1 or t_split < 0 (or the ray runs parallel), only the far one when t_split <
/// t0, else the near one with [t0, t_split] and the far one with [t_split, t1] later (a stack); in a
/// leaf test its triangles; stop as soon as the nearest hit so far has t <= the current cell's t1.
/// The same hit as bvh_closest_hit (ties to the smaller index). `stats` counts nodes visited.
Hit kdtree_closest_hit(const KdTree& tree, const std::vector<Triangle>& triangles, const Ray& ray,
                       bool watertight, TraversalStats* stats);

/// How a secondary ray leaves a surface without hitting it again (shadow acne).
enum class SelfIntersection {
  Offset = 0,  ///< start at point + epsilon * n_f (n_f: the normal facing the new ray's side), t_min 0
  TMin = 1,    ///< start at the point, t_min = epsilon
  None = 2,    ///< start at the point, t_min = 0 (shows the acne)
};

/// What the framework found where a ray hit (the nearest hit of triangles, spheres and planes).
struct SurfaceHit {
  bool found = false;
  float t = kInfinity;
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f};  ///< unit, the surface's (interpolated for meshes): not flipped to the ray
  glm::vec3 kd{0.0f};      ///< diffuse colour
  glm::vec3 ks{0.0f};      ///< specular colour
  float shininess = 32.0f;
  float reflectivity = 0.0f;  ///< the mirror's share in [0, 1]
};

/// The scene as 09.6 sees it, given by the framework: its nearest hit and shadow tests (through the
/// acceleration structure the knob picks), lights and background.
class RayScene {
 public:
  virtual ~RayScene() = default;
  /// The nearest hit of `ray` (found = false: none).
  virtual SurfaceHit closest(const Ray& ray) const = 0;
  /// Whether anything is hit with t in (t_min, t_max).
  virtual bool occluded(const Ray& ray) const = 0;
  virtual const std::vector<Light>& lights() const = 0;
  virtual glm::vec3 background() const = 0;
};

/// The tracer's knobs.
struct TraceSettings {
  int max_depth = 4;  ///< mirror bounces after the camera ray (0: no reflection rays)
  SelfIntersection guard = SelfIntersection::Offset;
  float epsilon = 1e-4f;  ///< the offset or t_min, in world units (the framework scales it to the scene)
};

/// What one light contributes where it is not blocked, given (not a task): the light's direction
/// and distance from `point` (directional: infinite; ambient: zero direction) and the local model of
/// module 05 (ambient kd * radiance; otherwise Lambert plus Blinn-Phong, the normal flipped to face
/// `to_eye`).
struct LightSample {
  glm::vec3 to_light{0.0f};  ///< unit; zero for ambient light
  float distance = 0.0f;     ///< to the light (kInfinity for a directional light)
  glm::vec3 color{0.0f};     ///< the light's contribution at the point, when visible
};
LightSample light_sample(const Light& light, const SurfaceHit& surface, glm::vec3 to_eye);

/// 09.6 — The ray that starts at `surface` towards `direction` (a shadow ray to a light, or a mirror
/// ray), guarded against hitting the surface again as `settings.guard` says; t_max is `t_max`
/// (shortened by the offset's own length for Offset, so a shadow ray stops before the light).
Ray secondary_ray(const SurfaceHit& surface, glm::vec3 direction, float t_max, const TraceSettings& settings);

/// 09.6 — Whitted ray tracing: the colour seen along `ray`. No hit: the background. A hit: the sum
/// over lights of light_sample's colour where the shadow ray (secondary_ray towards to_light, t_max
/// its distance) is not occluded (ambient light is never shadowed); plus, when reflectivity > 0 and
/// depth < max_depth, reflectivity times trace() of the mirror ray (direction reflected about the
/// normal) at depth + 1, the local part weighted by (1 - reflectivity). Every channel clamped to
/// [0, 1]; NaN gives 0. The camera ray has depth 0.
glm::vec3 trace(const RayScene& scene, const Ray& ray, int depth, const TraceSettings& settings);

}  // namespace gfxlab::ray_tracing

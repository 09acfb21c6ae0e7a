#pragma once
// Module 13's references (the gfxlab_truth library: the check runner never links them): the rules
// of contracts/implicit.h written again in long double, the analytic ray intersections (sphere,
// plane, box), the first hit of any tree by a march that cannot overstep (safety 1 / L with the
// scene's Lipschitz bound, a tolerance of 1e-12) refined by bisection, and marching cubes written
// again for the vertex and triangle counts and the vertex positions.

#include <array>
#include <optional>
#include <vector>

#include "contracts/implicit.h"

namespace gfxlab::implicit {

using Real = long double;

/// The tree's value at p, the contract's rules in long double.
double reference_distance(const CsgTree& tree, const Vec3& p);
/// One primitive's.
double reference_primitive(const Primitive& primitive, const Vec3& p);
/// The gradient of the plain shape (primitive_gradient's rule).
Vec3 reference_gradient(const Primitive& primitive, const Vec3& p);

/// smooth_union's rule and distance_kind's.
double reference_smooth_union(double a, double b, double k);
DistanceKind reference_distance_kind(Operation op, double a, double b, double k);

/// sphere_trace's rule (on `f`, in double).
MarchResult reference_sphere_trace(const Sdf& f, const Ray& ray, const MarchSettings& settings);
/// soft_shadow's rule.
double reference_soft_shadow(const Sdf& f, const Vec3& point, const Vec3& to_light, double t_min,
                             double t_max, double k, int max_steps);

/// The analytic first hit in [t_min, t_max] of the sphere (centre, radius), the plane (dot(n, p) =
/// offset, unit n) and the box (centre, half sizes); nothing for a miss. From inside: nothing (the
/// march reports Inside).
std::optional<double> analytic_sphere_hit(const Ray& ray, const Vec3& center, double radius);
std::optional<double> analytic_plane_hit(const Ray& ray, const Vec3& normal, double offset);
std::optional<double> analytic_box_hit(const Ray& ray, const Vec3& center, const Vec3& half_size);

/// The first t in [t_min, t_max] where the tree's value reaches 0: a march by reference_distance
/// with safety 1 / lipschitz and tolerance 1e-12 (at most 200000 steps), refined by bisection on
/// the sign. Nothing for a miss or a ray starting inside.
std::optional<double> reference_first_hit(const CsgTree& tree, const Ray& ray, double lipschitz);

/// face_contour's rule.
std::vector<FaceSegment> reference_face_contour(const std::array<double, 4>& values, double iso);
/// marching_cubes' rule (its vertices, in its order, and its triangles).
TriangleMesh reference_marching_cubes(const Grid& grid, double iso);
/// sample_grid's samples, by reference_distance.
Grid reference_grid(const CsgTree& tree, const Vec3& lo, const Vec3& hi, int n);

}  // namespace gfxlab::implicit

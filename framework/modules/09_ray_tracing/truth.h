#pragma once
// Module 09's ground truth, the framework's own: brute-force nearest hits in double precision
// (every triangle with geometry/ray.h's Möller-Trumbore, the spheres and planes solved in double),
// shaded as trace() says, with the framework's own recursion.

#include <cstdint>
#include <vector>

#include "image/image.h"
#include "modules/09_ray_tracing/scene.h"

namespace gfxlab::ray_tracing {

/// The nearest primitive along a ray in double: index (triangles, then spheres, then planes; -1:
/// none) and t.
struct ReferenceHit {
  int primitive = -1;
  double t = 0;
};

/// The camera ray through pixel centre (x + 0.5, y + 0.5), in double, as camera_ray says (09.1).
void reference_camera_ray(const RayCamera& camera, int x, int y, int width, int height, glm::dvec3& origin,
                          glm::dvec3& direction, double& t_min);

/// The SAH cost (each interior node's surface-area share times `settings.traversal_cost`, each leaf's
/// times its count, shares of the root's area) of the tree 09.3's contract makes over `boxes`,
/// built here from the contract's words (bins over the centroid bounds, the cheapest plane of all
/// axes, the leaf and median rules), decisions in float as the contract computes them.
double reference_bvh_cost(const std::vector<Aabb>& boxes, const BvhSettings& settings);

/// The stable quadratic's nearest root in (t_min, t_max) of a sphere, in double; -1 for none.
double reference_sphere_t(const RtSphere& sphere, const glm::dvec3& origin, const glm::dvec3& direction,
                          double t_min, double t_max);
/// The plane's t in (t_min, t_max), in double; -1 for none (parallel: none).
double reference_plane_t(const RtPlane& plane, const glm::dvec3& origin, const glm::dvec3& direction,
                         double t_min, double t_max);

/// The nearest of `triangles` (geometry/ray.h's Möller-Trumbore in double, ties to the smaller
/// index) with t in (t_min, t_max).
ReferenceHit reference_nearest_triangle(const std::vector<Triangle>& triangles, const glm::dvec3& origin,
                                        const glm::dvec3& direction, double t_min, double t_max);

/// The brute-force nearest hit of origin + t direction, t in (t_min, t_max).
ReferenceHit reference_nearest(const TracedScene& scene, const glm::dvec3& origin,
                               const glm::dvec3& direction, double t_min, double t_max);

/// The camera rays' nearest hits (per pixel, row-major from the bottom), in double.
std::vector<ReferenceHit> reference_primary_hits(const TracedScene& scene, int width, int height);

/// The scene traced as 09.6 says (offset guard, `max_depth` bounces), every hit the double brute
/// force's.
Image reference_image(const TracedScene& scene, int width, int height, int max_depth);

}  // namespace gfxlab::ray_tracing

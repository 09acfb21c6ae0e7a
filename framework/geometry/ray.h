#pragma once
// Rays against triangles, in double: the ray casts of the modules' ground truths (06's textured
// surface, 07's visible points and shadow rays).

#include <optional>

#include <glm/vec3.hpp>

namespace gfxlab {

/// Where a ray meets a triangle: origin + t direction = (1 - b1 - b2) a + b1 b + b2 c.
struct RayHit {
  double t = 0;   ///< the ray parameter (in units of `direction`); may be <= 0, behind the origin
  double b1 = 0;  ///< the barycentric weight of corner b
  double b2 = 0;  ///< the barycentric weight of corner c
};

/// Möller-Trumbore: the hit of the line origin + t direction on triangle (a, b, c), either face,
/// edges included; nothing when it misses, runs parallel to the triangle or the triangle is
/// degenerate. Callers choose the range of t they accept.
std::optional<RayHit> intersect_triangle(const glm::dvec3& origin, const glm::dvec3& direction,
                                         const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

}  // namespace gfxlab

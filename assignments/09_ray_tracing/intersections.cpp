// 09.2 — Ray-plane, ray-sphere and ray-triangle intersections. Your code goes here; see
// framework/contracts/ray_tracing.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/ray_tracing.h"

namespace gfxlab::ray_tracing {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

float intersect_plane(const Ray& ray, glm::vec3 point, glm::vec3 normal) {
  // TODO(09.2): the plane's t, as contracts/ray_tracing.h says for intersect_plane.
  (void)ray, (void)point, (void)normal;
  return kInfinity;
}

float intersect_sphere(const Ray& ray, glm::vec3 center, float radius) {
  // TODO(09.2): the nearest root by the stable quadratic, as contracts/ray_tracing.h says for
  // intersect_sphere.
  (void)ray, (void)center, (void)radius;
  return kInfinity;
}

TriangleHit intersect_triangle(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  // TODO(09.2): Möller-Trumbore, as contracts/ray_tracing.h says for intersect_triangle.
  (void)ray, (void)a, (void)b, (void)c;
  return {};
}

TriangleHit intersect_triangle_watertight(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  // TODO(09.2): the watertight test, as contracts/ray_tracing.h says for intersect_triangle_watertight.
  (void)ray, (void)a, (void)b, (void)c;
  return {};
}

}  // namespace gfxlab::ray_tracing

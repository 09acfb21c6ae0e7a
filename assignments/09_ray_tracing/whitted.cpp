// 09.6 — Whitted ray tracing. Your code goes here; see framework/contracts/ray_tracing.h for the
// contract.
#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "contracts/ray_tracing.h"

namespace gfxlab::ray_tracing {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

Ray secondary_ray(const SurfaceHit& surface, glm::vec3 direction, float t_max,
                  const TraceSettings& settings) {
  // TODO(09.6): the guarded secondary ray, as contracts/ray_tracing.h says for secondary_ray.
  (void)settings;
  return {surface.point, direction, 0.0f, t_max};
}

glm::vec3 trace(const RayScene& scene, const Ray& ray, int depth, const TraceSettings& settings) {
  // TODO(09.6): shadow rays and mirror reflection, as contracts/ray_tracing.h says for trace. For
  // now: the surface's diffuse colour where the ray hits something (no light, no shadows).
  (void)depth, (void)settings;
  const SurfaceHit surface = scene.closest(ray);
  return glm::clamp(surface.found ? surface.kd : scene.background(), glm::vec3(0.0f), glm::vec3(1.0f));
}

}  // namespace gfxlab::ray_tracing

// 09.6 — Whitted ray tracing: the local model where no shadow ray is blocked, plus mirror
// reflection to a depth limit; secondary rays guarded against hitting their own surface.
#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "contracts/ray_tracing.h"

namespace gfxlab::ray_tracing {

namespace {

/// Every channel clamped to [0, 1]; NaN gives 0.
glm::vec3 output_color(glm::vec3 c) {
  for (int k = 0; k < 3; ++k) c[k] = c[k] > 0.0f ? std::min(c[k], 1.0f) : 0.0f;
  return c;
}

/// The mirror direction of unit `d` about unit `n`.
glm::vec3 mirror(glm::vec3 d, glm::vec3 n) {
  return d - 2.0f * glm::dot(d, n) * n;
}

}  // namespace

Ray secondary_ray(const SurfaceHit& surface, glm::vec3 direction, float t_max,
                  const TraceSettings& settings) {
  Ray ray;
  ray.origin = surface.point;
  ray.direction = direction;
  ray.t_max = t_max;
  switch (settings.guard) {
    case SelfIntersection::Offset: {
      const glm::vec3 n = glm::dot(surface.normal, direction) >= 0.0f ? surface.normal : -surface.normal;
      ray.origin = surface.point + settings.epsilon * n;
      ray.t_max = t_max - settings.epsilon;
      break;
    }
    case SelfIntersection::TMin:
      ray.t_min = settings.epsilon;
      break;
    case SelfIntersection::None:
      break;
  }
  return ray;
}

glm::vec3 trace(const RayScene& scene, const Ray& ray, int depth, const TraceSettings& settings) {
  const SurfaceHit surface = scene.closest(ray);
  if (!surface.found) return output_color(scene.background());
  const glm::vec3 to_eye = -glm::normalize(ray.direction);
  glm::vec3 local(0.0f);
  for (const Light& light : scene.lights()) {
    const LightSample sample = light_sample(light, surface, to_eye);
    const bool ambient = sample.to_light == glm::vec3(0.0f);
    if (ambient || !scene.occluded(secondary_ray(surface, sample.to_light, sample.distance, settings)))
      local += sample.color;
  }
  if (!(surface.reflectivity > 0.0f) || depth >= settings.max_depth) return output_color(local);
  const glm::vec3 reflected = mirror(-to_eye, surface.normal);
  const glm::vec3 mirrored =
      trace(scene, secondary_ray(surface, reflected, kInfinity, settings), depth + 1, settings);
  const float k = std::min(surface.reflectivity, 1.0f);
  return output_color((1.0f - k) * local + k * mirrored);
}

}  // namespace gfxlab::ray_tracing

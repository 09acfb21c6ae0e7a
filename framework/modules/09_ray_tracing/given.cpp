// The helpers contracts/ray_tracing.h gives the student, defined by the framework. Student code may
// call what this file defines; it may call nothing else of the module's (cmake/StudentSymbols.cmake).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "contracts/ray_tracing.h"
#include "contracts/shading.h"

namespace gfxlab::ray_tracing {

Aabb enclose(const Aabb& a, const Aabb& b) {
  return {glm::min(a.lo, b.lo), glm::max(a.hi, b.hi)};
}

Aabb enclose(const Aabb& a, glm::vec3 p) {
  return {glm::min(a.lo, p), glm::max(a.hi, p)};
}

float surface_area(const Aabb& box) {
  const glm::vec3 e = box.hi - box.lo;
  if (!(e.x >= 0 && e.y >= 0 && e.z >= 0)) return 0.0f;
  return 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
}

glm::vec3 centroid(const Aabb& box) {
  return 0.5f * (box.lo + box.hi);
}

namespace {

/// Module 05's spot cone: smoothstep from the outer to the inner angle (a hard edge when they meet).
float spot_factor(const Light& light, glm::vec3 to_light) {
  const float c = glm::dot(-to_light, light.direction);
  const float c_in = std::cos(glm::radians(light.inner_degrees));
  const float c_out = std::cos(glm::radians(light.outer_degrees));
  if (c_in <= c_out) return c >= c_out ? 1.0f : 0.0f;
  const float t = std::clamp((c - c_out) / (c_in - c_out), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

LightSample light_sample(const Light& light, const SurfaceHit& surface, glm::vec3 to_eye) {
  LightSample out;
  glm::vec3 radiance = light.color * light.intensity;
  if (light.type == LightType::Ambient) {
    out.color = glm::min(surface.kd * radiance, glm::vec3(shading::kMaxRadiance));
    return out;
  }
  if (light.type == LightType::Directional) {
    out.to_light = -light.direction;
    out.distance = kInfinity;
  } else {
    const glm::vec3 v = light.position - surface.point;
    out.distance = glm::length(v);
    if (!(out.distance > 0.0f) || !std::isfinite(out.distance)) return {};  // a light at the point
    out.to_light = v / out.distance;
    radiance /= std::max(out.distance * out.distance, shading::kMinDistanceSquared);
    if (light.type == LightType::Spot) radiance *= spot_factor(light, out.to_light);
  }
  radiance = glm::min(radiance, glm::vec3(shading::kMaxRadiance));
  const glm::vec3 n = glm::dot(surface.normal, to_eye) < 0.0f ? -surface.normal : surface.normal;
  const float n_dot_l = glm::dot(n, out.to_light);
  if (!(n_dot_l > 0.0f)) return out;  // the light is behind the surface as the eye sees it
  const glm::vec3 h = shading::safe_normalize(out.to_light + to_eye);
  const float specular = std::pow(std::max(0.0f, glm::dot(n, h)), surface.shininess);
  out.color = (surface.kd * n_dot_l + surface.ks * specular) * radiance;
  return out;
}

}  // namespace gfxlab::ray_tracing

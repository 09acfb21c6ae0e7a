// 05.1, 05.2, 05.3 — The reflection model: Lambertian diffuse, Phong and Blinn-Phong specular, and
// the sum over the lights at one surface point. See framework/contracts/shading.h for the contract.
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/shading.h"

namespace gfxlab::shading {

namespace {

/// x^s with x^0 = 1 (also for x = 0), for x >= 0.
float specular_power(float x, float shininess) {
  return shininess == 0.0f ? 1.0f : std::pow(x, shininess);
}

/// The output rule: each channel clamped to [0, 1], NaN to 0.
float output_channel(float c) {
  return c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
}

}  // namespace

glm::vec3 diffuse(glm::vec3 kd, glm::vec3 n, glm::vec3 l, glm::vec3 radiance) {
  const float n_dot_l = glm::dot(n, l);
  if (!(n_dot_l > 0.0f)) return glm::vec3(0.0f);
  return kd * n_dot_l * radiance;
}

glm::vec3 phong_specular(glm::vec3 ks, float shininess, glm::vec3 n, glm::vec3 l, glm::vec3 v,
                         glm::vec3 radiance) {
  const float n_dot_l = glm::dot(n, l);
  if (!(n_dot_l > 0.0f)) return glm::vec3(0.0f);
  const glm::vec3 r = 2.0f * n_dot_l * n - l;  // the reflection of L about N
  const float r_dot_v = std::max(0.0f, glm::dot(r, v));
  return ks * specular_power(r_dot_v, shininess) * radiance;
}

glm::vec3 blinn_phong_specular(glm::vec3 ks, float shininess, glm::vec3 n, glm::vec3 l, glm::vec3 v,
                               glm::vec3 radiance) {
  if (!(glm::dot(n, l) > 0.0f)) return glm::vec3(0.0f);
  const glm::vec3 h = safe_normalize(l + v);  // the half vector
  const float n_dot_h = std::max(0.0f, glm::dot(n, h));
  return ks * specular_power(n_dot_h, shininess) * radiance;
}

glm::vec3 shade_point(const SurfacePoint& surface, glm::vec3 eye, const std::vector<Light>& lights,
                      SpecularModel model) {
  const glm::vec3 n = safe_normalize(surface.normal);
  const glm::vec3 v = safe_normalize(eye - surface.position);
  glm::vec3 color(0.0f);
  for (const Light& light : lights) {
    const LightArrival arrival = light_arriving(light, surface.position);
    if (light.type == LightType::Ambient) {
      color += surface.ka * arrival.radiance;
      continue;
    }
    const glm::vec3 l = arrival.to_light;
    color += diffuse(surface.kd, n, l, arrival.radiance);
    color += model == SpecularModel::Phong
                 ? phong_specular(surface.ks, surface.shininess, n, l, v, arrival.radiance)
                 : blinn_phong_specular(surface.ks, surface.shininess, n, l, v, arrival.radiance);
  }
  return {output_channel(color.r), output_channel(color.g), output_channel(color.b)};
}

}  // namespace gfxlab::shading

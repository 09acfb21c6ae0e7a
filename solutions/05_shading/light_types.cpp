// 05.4 — The light types of the notes: ambient, directional, point (1 / d^2) and spot (a cone with a
// smooth edge). See framework/contracts/shading.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "contracts/shading.h"

namespace gfxlab::shading {

namespace {

/// The spot's cone factor for c, the cosine of the angle between its axis and the way to the point.
float cone_factor(const Light& spot, float c) {
  const float c_in = std::cos(glm::radians(spot.inner_degrees));
  const float c_out = std::cos(glm::radians(spot.outer_degrees));
  if (c_in <= c_out) return c >= c_out ? 1.0f : 0.0f;  // inner == outer: a hard edge
  const float t = std::clamp((c - c_out) / (c_in - c_out), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);  // smoothstep
}

glm::vec3 clamp_radiance(glm::vec3 radiance) {
  for (int k = 0; k < 3; ++k) radiance[k] = radiance[k] > 0.0f ? std::min(radiance[k], kMaxRadiance) : 0.0f;
  return radiance;
}

}  // namespace

LightArrival light_arriving(const Light& light, glm::vec3 point) {
  LightArrival arrival;
  const glm::vec3 emitted = light.color * light.intensity;
  switch (light.type) {
    case LightType::Ambient:
      arrival.radiance = emitted;
      break;
    case LightType::Directional:
      arrival.to_light = -light.direction;
      arrival.radiance = emitted;
      break;
    case LightType::Point:
    case LightType::Spot: {
      const glm::vec3 d = light.position - point;
      const float d2 = glm::dot(d, d);
      arrival.to_light = safe_normalize(d);
      arrival.radiance = emitted / std::max(d2, kMinDistanceSquared);  // 1 / d^2
      if (light.type == LightType::Spot) {
        const bool at_light = arrival.to_light == glm::vec3(0.0f);
        const float c = glm::dot(-arrival.to_light, light.direction);
        arrival.radiance *= at_light ? 0.0f : cone_factor(light, c);
      }
      break;
    }
  }
  arrival.radiance = clamp_radiance(arrival.radiance);
  return arrival;
}

}  // namespace gfxlab::shading

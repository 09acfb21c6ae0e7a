// 05.4 — The light types of the notes: ambient, directional, point (1 / d^2) and spot (a cone with a
// smooth edge). Your code goes here; see framework/modules/shading.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "modules/shading.h"

namespace gfxlab::shading {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

LightArrival light_arriving(const Light& light, glm::vec3 point) {
  // TODO(05.4): by light.type: ambient (no direction), directional (to_light = -direction), point
  // (safe_normalize(position - point), radiance / max(d^2, kMinDistanceSquared)), spot (a point light
  // times the smoothstep cone factor; a hard edge when inner == outer). Clamp every radiance channel
  // to [0, kMaxRadiance]. Replace the placeholder below.
  (void)point;
  LightArrival arrival;
  arrival.radiance = light.color * 0.0f;
  return arrival;
}

}  // namespace gfxlab::shading

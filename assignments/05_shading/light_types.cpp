// 05.4 — The light types of the notes: ambient, directional, point (1 / d^2) and spot (a cone with a
// smooth edge). Your code goes here; see framework/contracts/shading.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "contracts/shading.h"

namespace gfxlab::shading {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

LightArrival light_arriving(const Light& light, glm::vec3 point) {
  // TODO(05.4): the four light types of the notes, as contracts/shading.h says for light_arriving.
  (void)point;
  LightArrival arrival;
  arrival.radiance = light.color * 0.0f;
  return arrival;
}

}  // namespace gfxlab::shading

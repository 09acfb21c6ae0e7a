// 07.4 — Percentage-closer filtering; 07.5 — the border rule and the whole visibility of a point.
// Your code goes here; see framework/contracts/shadow_maps.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/shading.h"
#include "contracts/shadow_maps.h"

namespace gfxlab::shadow_maps {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

float pcf_visibility(const ShadowMap& map, glm::vec2 uv, float depth, float bias, int radius) {
  // TODO(07.4): percentage-closer filtering, as contracts/shadow_maps.h says for pcf_visibility.
  (void)map, (void)uv, (void)depth, (void)bias, (void)radius;
  return 1.0f;
}

float stored_depth(const ShadowMap& map, int x, int y) {
  // TODO(07.5): the stored or the border depth, as contracts/shadow_maps.h says for stored_depth.
  (void)map, (void)x, (void)y;
  return 1.0f;
}

bool inside_light_frustum(glm::vec4 light_space) {
  // TODO(07.5): the frustum test, as contracts/shadow_maps.h says for inside_light_frustum.
  (void)light_space;
  return false;
}

float shadow_visibility(const ShadowCaster& caster, glm::vec3 p, glm::vec3 n,
                        const ShadowSettings& settings) {
  // TODO(07.5): a point's visibility, as contracts/shadow_maps.h says for shadow_visibility.
  (void)caster, (void)p, (void)n, (void)settings;
  return 1.0f;
}

}  // namespace gfxlab::shadow_maps

// 07.4 — Percentage-closer filtering; 07.5 — the border rule and the whole visibility of a point.
// Your code goes here; see framework/modules/shadow_maps.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "modules/shading.h"
#include "modules/shadow_maps.h"

namespace gfxlab::shadow_maps {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

float pcf_visibility(const ShadowMap& map, glm::vec2 uv, float depth, float bias, int radius) {
  // TODO(07.4): r = clamp(radius, 0, kMaxPcfRadius); the fraction of shadow_test(...) == lit among
  // the (2r + 1)^2 texels centred on shadow_texel(uv, map.size). Replace the placeholder below.
  (void)map, (void)uv, (void)depth, (void)bias, (void)radius;
  return 1.0f;
}

float stored_depth(const ShadowMap& map, int x, int y) {
  // TODO(07.5): map.depth[y * size + x] inside the map; 1 (the border depth) outside it, also for an
  // empty map. Replace the placeholder below.
  (void)map, (void)x, (void)y;
  return 1.0f;
}

bool inside_light_frustum(glm::vec4 light_space) {
  // TODO(07.5): every component finite, w > 0, and u, v, d each in [0, 1]. Replace the placeholder
  // below.
  (void)light_space;
  return false;
}

float shadow_visibility(const ShadowCaster& caster, glm::vec3 p, glm::vec3 n,
                        const ShadowSettings& settings) {
  // TODO(07.5): N = shading::safe_normalize(n); L towards the light; the bias of settings.bias for
  // N.L; normal offset moves p first; to_light_space; outside the frustum 1; else pcf_visibility.
  // Replace the placeholder below (everything lit).
  (void)caster, (void)p, (void)n, (void)settings;
  return 1.0f;
}

}  // namespace gfxlab::shadow_maps

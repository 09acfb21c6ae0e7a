// 07.4 — Percentage-closer filtering; 07.5 — the border rule and the whole visibility of a point.
// See framework/contracts/shadow_maps.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/shading.h"
#include "contracts/shadow_maps.h"

namespace gfxlab::shadow_maps {

float pcf_visibility(const ShadowMap& map, glm::vec2 uv, float depth, float bias, int radius) {
  const int r = std::clamp(radius, 0, kMaxPcfRadius);
  const glm::ivec2 centre = shadow_texel(uv, map.size);
  int lit = 0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (shadow_test(map, centre.x + dx, centre.y + dy, depth, bias)) ++lit;
  const int taps = (2 * r + 1) * (2 * r + 1);
  return static_cast<float>(lit) / static_cast<float>(taps);
}

float stored_depth(const ShadowMap& map, int x, int y) {
  if (x < 0 || y < 0 || x >= map.size || y >= map.size) return 1.0f;
  const std::size_t i = static_cast<std::size_t>(y) * map.size + x;
  return i < map.depth.size() ? map.depth[i] : 1.0f;
}

bool inside_light_frustum(glm::vec4 light_space) {
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(light_space[k])) return false;
  if (!(light_space.w > 0.0f)) return false;
  for (int k = 0; k < 3; ++k)
    if (light_space[k] < 0.0f || light_space[k] > 1.0f) return false;
  return true;
}

float shadow_visibility(const ShadowCaster& caster, glm::vec3 p, glm::vec3 n,
                        const ShadowSettings& settings) {
  const Light& light = caster.light;
  const glm::vec3 normal = shading::safe_normalize(n);
  const glm::vec3 to_light =
      light.type == LightType::Spot ? shading::safe_normalize(light.position - p) : -light.direction;
  const float bias = shadow_bias(settings.bias, settings.bias_amount, glm::dot(normal, to_light));
  if (settings.bias == BiasMode::NormalOffset)
    p = normal_offset_point(p, normal, settings.normal_offset_texels,
                            texel_world_size(light, caster.bounds, p, caster.map.size));
  const glm::vec4 light_space = to_light_space(caster.view_projection, p);
  if (!inside_light_frustum(light_space)) return 1.0f;
  return pcf_visibility(caster.map, glm::vec2(light_space), light_space.z, bias, settings.pcf_radius);
}

}  // namespace gfxlab::shadow_maps

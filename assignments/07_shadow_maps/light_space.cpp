// 07.1 — The light's view-projection and the depth pass into the shadow map; 07.2 — light space,
// the texel lookup and the shadow test. Your code goes here; see framework/contracts/shadow_maps.h
// for the contract.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "contracts/shadow_maps.h"
#include "geometry/pipeline.h"
#include "modules/software_pipeline/pipeline.h"

namespace gfxlab::shadow_maps {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

glm::mat4 light_view_projection(const Light& light, const ShadowBounds& bounds) {
  // TODO(07.1): the light's frustum, as contracts/shadow_maps.h says for light_view_projection.
  (void)light, (void)bounds;
  return glm::mat4(1.0f);
}

ShadowMap render_shadow_map(const std::vector<glm::vec3>& world_positions,
                            const std::vector<std::uint32_t>& indices, const glm::mat4& view_projection,
                            int size) {
  // TODO(07.1): the depth pass with software::draw, as contracts/shadow_maps.h says; placeholder: empty.
  (void)world_positions, (void)indices, (void)view_projection;
  ShadowMap map;
  map.size = size;
  map.depth.assign(static_cast<std::size_t>(std::max(size, 0)) * std::max(size, 0), 1.0f);
  return map;
}

glm::vec4 to_light_space(const glm::mat4& view_projection, glm::vec3 p) {
  // TODO(07.2): p in light space (u, v, d, w), as contracts/shadow_maps.h says for to_light_space.
  (void)view_projection, (void)p;
  return glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

glm::ivec2 shadow_texel(glm::vec2 uv, int size) {
  // TODO(07.2): the nearest texel, as contracts/shadow_maps.h says for shadow_texel.
  (void)uv, (void)size;
  return glm::ivec2(0, 0);
}

bool shadow_test(const ShadowMap& map, int x, int y, float depth, float bias) {
  // TODO(07.2): the shadow test, as contracts/shadow_maps.h says for shadow_test.
  (void)map, (void)x, (void)y, (void)depth, (void)bias;
  return true;
}

}  // namespace gfxlab::shadow_maps

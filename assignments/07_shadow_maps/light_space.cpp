// 07.1 — The light's view-projection and the depth pass into the shadow map; 07.2 — light space,
// the texel lookup and the shadow test. Your code goes here; see framework/modules/shadow_maps.h
// for the contract.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "geometry/pipeline.h"
#include "modules/shadow_maps.h"
#include "modules/software_pipeline.h"

namespace gfxlab::shadow_maps {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

glm::mat4 light_view_projection(const Light& light, const ShadowBounds& bounds) {
  // TODO(07.1): directional: glm::ortho(-r, r, -r, r, r, 3r) * glm::lookAt(center - 2r direction,
  // center, light_up(direction)); spot: glm::perspective(2h, 1, shadow_near, shadow_far) *
  // glm::lookAt(position, position + direction, light_up(direction)), h the clamped outer cone in
  // radians; other lights: the identity. Replace the placeholder below.
  (void)light, (void)bounds;
  return glm::mat4(1.0f);
}

ShadowMap render_shadow_map(const std::vector<glm::vec3>& world_positions,
                            const std::vector<std::uint32_t>& indices, const glm::mat4& view_projection,
                            int size) {
  // TODO(07.1): the depth pass. Each vertex: to_pipeline_clip(view_projection * (p, 1),
  // pipeline_viewport(size, size)); software::draw with culling None, no varyings, into a
  // Framebuffer(size, size, true) whose depth is cleared to 1; then copy its depth buffer into the
  // map. Replace the placeholder below (a map with nothing drawn: everything lit).
  (void)world_positions, (void)indices, (void)view_projection;
  ShadowMap map;
  map.size = size;
  map.depth.assign(static_cast<std::size_t>(std::max(size, 0)) * std::max(size, 0), 1.0f);
  return map;
}

glm::vec4 to_light_space(const glm::mat4& view_projection, glm::vec3 p) {
  // TODO(07.2): clip = view_projection * (p, 1); (ndc.x / 2 + 1/2, ndc.y / 2 + 1/2, ndc.z / 2 + 1/2,
  // clip.w) with ndc = clip.xyz / clip.w. Replace the placeholder below.
  (void)view_projection, (void)p;
  return glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

glm::ivec2 shadow_texel(glm::vec2 uv, int size) {
  // TODO(07.2): (floor(u size), floor(v size)), each clamped to [-1, size] as a float before the
  // conversion to int; NaN gives -1. Replace the placeholder below.
  (void)uv, (void)size;
  return glm::ivec2(0, 0);
}

bool shadow_test(const ShadowMap& map, int x, int y, float depth, float bias) {
  // TODO(07.2): lit when depth - bias <= stored_depth(map, x, y). Replace the placeholder below.
  (void)map, (void)x, (void)y, (void)depth, (void)bias;
  return true;
}

}  // namespace gfxlab::shadow_maps

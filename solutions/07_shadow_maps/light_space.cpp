// 07.1 — The light's view-projection and the depth pass into the shadow map; 07.2 — light space,
// the texel lookup and the shadow test. See framework/contracts/shadow_maps.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "contracts/shadow_maps.h"
#include "geometry/pipeline.h"
#include "modules/software_pipeline/pipeline.h"

namespace gfxlab::shadow_maps {

namespace {

/// The spot's half field of view, clamped, in radians.
float spot_half_angle(const Light& light) {
  return glm::radians(std::clamp(light.outer_degrees, kMinSpotHalfDegrees, kMaxSpotHalfDegrees));
}

}  // namespace

glm::mat4 light_view_projection(const Light& light, const ShadowBounds& bounds) {
  const glm::vec3 up = light_up(light.direction);
  if (light.type == LightType::Directional) {
    const float r = bounds.radius;
    const glm::vec3 eye = bounds.center - 2.0f * r * light.direction;
    return glm::ortho(-r, r, -r, r, r, 3.0f * r) * glm::lookAt(eye, bounds.center, up);
  }
  if (light.type == LightType::Spot) {
    const glm::mat4 view = glm::lookAt(light.position, light.position + light.direction, up);
    return glm::perspective(2.0f * spot_half_angle(light), 1.0f, light.shadow_near, light.shadow_far) * view;
  }
  return glm::mat4(1.0f);
}

ShadowMap render_shadow_map(const std::vector<glm::vec3>& world_positions,
                            const std::vector<std::uint32_t>& indices, const glm::mat4& view_projection,
                            int size) {
  // The vertex stage: world -> the light's clip space, re-expressed for the pipeline viewport.
  const PipelineViewport viewport = pipeline_viewport(size, size);
  std::vector<software::Vertex> vertices(world_positions.size());
  for (std::size_t i = 0; i < world_positions.size(); ++i)
    vertices[i].clip = to_pipeline_clip(view_projection * glm::vec4(world_positions[i], 1.0f), viewport);
  // Depth only: both faces, no varyings, no colour buffer (so the fragment shader never runs).
  software::DrawSettings settings;
  settings.culling = software::Culling::None;
  settings.varying_count = 0;
  Framebuffer framebuffer = Framebuffer::depth_only(size, size);
  software::draw(
      vertices, indices, viewport, settings, [](const software::Fragment&) { return Color(0, 0, 0, 1); },
      framebuffer);
  ShadowMap map;
  map.size = size;
  map.depth.resize(static_cast<std::size_t>(size) * size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      map.depth[static_cast<std::size_t>(y) * size + x] = framebuffer.depth->at(x, y);
  return map;
}

glm::vec4 to_light_space(const glm::mat4& view_projection, glm::vec3 p) {
  const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {ndc.x * 0.5f + 0.5f, ndc.y * 0.5f + 0.5f, ndc.z * 0.5f + 0.5f, clip.w};
}

glm::ivec2 shadow_texel(glm::vec2 uv, int size) {
  const auto texel = [size](float c) {
    const float t = std::floor(c * static_cast<float>(size));
    if (!(t >= -1.0f)) return -1;  // also NaN
    return static_cast<int>(std::min(t, static_cast<float>(size)));
  };
  return {texel(uv.x), texel(uv.y)};
}

bool shadow_test(const ShadowMap& map, int x, int y, float depth, float bias) {
  return depth - bias <= stored_depth(map, x, y);
}

}  // namespace gfxlab::shadow_maps

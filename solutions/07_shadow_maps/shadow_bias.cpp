// 07.3 — The cures for shadow acne: constant bias, slope-scaled bias and normal offset. See
// framework/contracts/shadow_maps.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "contracts/shadow_maps.h"

namespace gfxlab::shadow_maps {

float shadow_bias(BiasMode mode, float amount, float n_dot_l) {
  switch (mode) {
    case BiasMode::Constant:
      return amount;
    case BiasMode::SlopeScaled: {
      if (!(n_dot_l > 0.0f)) return amount * kMaxSlopeScale;  // also NaN
      const float c = std::min(n_dot_l, 1.0f);
      const float tan_theta = std::sqrt(1.0f - c * c) / c;
      return amount * std::clamp(tan_theta, 1.0f, kMaxSlopeScale);
    }
    case BiasMode::None:
    case BiasMode::NormalOffset:
      break;
  }
  return 0.0f;
}

float texel_world_size(const Light& light, const ShadowBounds& bounds, glm::vec3 p, int size) {
  if (size < 1) return 0.0f;
  if (light.type == LightType::Directional) return 2.0f * bounds.radius / static_cast<float>(size);
  if (light.type == LightType::Spot) {
    const float along = std::max(glm::dot(p - light.position, light.direction), light.shadow_near);
    const float half =
        glm::radians(std::clamp(light.outer_degrees, kMinSpotHalfDegrees, kMaxSpotHalfDegrees));
    return 2.0f * along * std::tan(half) / static_cast<float>(size);
  }
  return 0.0f;
}

glm::vec3 normal_offset_point(glm::vec3 p, glm::vec3 n, float texels, float texel_size) {
  return p + n * (texels * texel_size);
}

}  // namespace gfxlab::shadow_maps

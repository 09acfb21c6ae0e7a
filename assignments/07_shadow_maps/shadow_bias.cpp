// 07.3 — The cures for shadow acne: constant bias, slope-scaled bias and normal offset. Your code
// goes here; see framework/contracts/shadow_maps.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "contracts/shadow_maps.h"

namespace gfxlab::shadow_maps {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

float shadow_bias(BiasMode mode, float amount, float n_dot_l) {
  // TODO(07.3): the depth bias of each mode, as contracts/shadow_maps.h says for shadow_bias.
  (void)mode, (void)amount, (void)n_dot_l;
  return 0.0f;
}

float texel_world_size(const Light& light, const ShadowBounds& bounds, glm::vec3 p, int size) {
  // TODO(07.3): a texel's world size at p, as contracts/shadow_maps.h says for texel_world_size.
  (void)light, (void)bounds, (void)p, (void)size;
  return 0.0f;
}

glm::vec3 normal_offset_point(glm::vec3 p, glm::vec3 n, float texels, float texel_size) {
  // TODO(07.3): p + n * texels * texel_size. Replace the placeholder below.
  (void)n, (void)texels, (void)texel_size;
  return p;
}

}  // namespace gfxlab::shadow_maps

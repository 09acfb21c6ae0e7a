#pragma once
// Module 07's references, in double precision and independent of the student's code: the functions
// of shadow_maps.h (for the value checks, the tests and the GL version's light matrix), and the
// ground truth of the sweep: a ray-cast shadow test from each visible point to the light against
// every triangle of the scene, so shadow error is measured rather than judged.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "contracts/shadow_maps.h"
#include "image/image.h"
#include "scene/scene.h"

namespace gfxlab::shadow_maps {

/// 07.1 in double.
glm::dmat4 reference_light_view_projection(const Light& light, const ShadowBounds& bounds);
/// 07.2 in double: (u, v, d, w).
glm::dvec4 reference_to_light_space(const glm::dmat4& view_projection, glm::dvec3 p);
/// 07.3 in double.
double reference_shadow_bias(BiasMode mode, double amount, double n_dot_l);
/// 07.3 in double.
double reference_texel_world_size(const Light& light, const ShadowBounds& bounds, glm::dvec3 p, int size);
/// 07.4 (with 07.2's texel and test and 07.5's border) in double.
double reference_pcf_visibility(const ShadowMap& map, glm::dvec2 uv, double depth, double bias, int radius);
/// 07.5's frustum rule in double.
bool reference_inside_light_frustum(glm::dvec4 light_space);
/// 07.5's shadow_visibility in double (the map itself as stored).
double reference_shadow_visibility(const ShadowCaster& caster, glm::dvec3 p, glm::dvec3 n,
                                   const ShadowSettings& settings);

/// A shadow map ray-cast at texel centres in double: the nearest hit of each texel's ray (both faces)
/// as 07.2's depth d, 1 where the ray hits nothing; `triangle` the hit triangle (-1 for none).
struct ReferenceDepthMap {
  int size = 0;
  std::vector<double> depth;
  std::vector<int> triangle;
};
ReferenceDepthMap reference_depth_map(const std::vector<glm::vec3>& world_positions,
                                      const std::vector<std::uint32_t>& indices,
                                      const glm::dmat4& view_projection, int size);

/// One pixel of the ray-cast truth.
enum class TruthClass : unsigned char {
  Background,  ///< the primary ray hits nothing
  Unlit,       ///< the light does not reach the front of the surface (N.L <= 0, outside a spot's cone): not
               ///< counted
  Lit,         ///< no triangle between the point and the light
  Shadowed,    ///< some triangle between the point and the light
};

/// The colours the truth image uses: Lit white, Shadowed black, Unlit blue (0.2, 0.2, 0.6),
/// Background magenta (0.6, 0, 0.6).
Color truth_color(TruthClass c);
/// The class a truth image's pixel colour stands for (the nearest of truth_color's).
TruthClass truth_class(const Color& c);

/// The ray-cast truth for the first light with casts_shadows, width x height: at each pixel centre
/// the nearest front-facing hit of the camera's ray (double, every triangle), then a shadow ray
/// from it (offset 1e-6 r along the face normal) towards the light against every triangle, both
/// faces. Nothing when no light casts shadows.
std::optional<Image> shadow_truth_image(const Scene& scene, int width, int height);

/// Wrongly lit (truth Shadowed, image visibility >= 0.5: peter-panning, light leaking) and wrongly
/// shadowed (truth Lit, image visibility < 0.5: acne) pixels of a visibility-view `image` against
/// the truth image, over the pixels where the truth is Lit or Shadowed and the image is not `background`.
struct ShadowErrors {
  std::size_t wrongly_lit = 0;
  std::size_t wrongly_shadowed = 0;
  std::size_t counted = 0;
};
ShadowErrors shadow_errors(const Image& image, const Image& truth, const Color& background);

}  // namespace gfxlab::shadow_maps

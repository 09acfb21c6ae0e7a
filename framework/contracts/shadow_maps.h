#pragma once
// Module 07 — Shadow maps. The student's contract: the functions declared here are the ones you
// write, in assignments/07_shadow_maps/ (C++ for the CPU version), together with the GL version's
// shaders shadow_maps.vert and shadow_maps.frag in the same folder. Do not change this file.
//
// Module 07 builds on 04 and 05: the CPU version draws the depth pass and the shaded pass with your
// rasterizer of modules 02-04 (framework/modules/software_pipeline/pipeline.h) and lights with your 05
// (shading::shade_point), so a bug there shows up here too.
//
// The two passes, as in the notes:
//  1. The depth pass (07.1): for every light with "casts_shadows" (directional and spot lights
//     only), the scene's triangles are drawn from the light, with its view-projection matrix, into
//     a size x size depth buffer: the shadow map. Both faces are drawn (no culling), depth test
//     LESS, depth stored as the 24-bit z-buffer of module 04 stores it (quantize_depth, Unorm24).
//  2. The shaded pass (07.2-07.5): each visible point p with normal N gets, for each
//     shadow-casting light, a visibility in [0, 1] (shadow_visibility: 1 lit, 0 in shadow); that
//     light's intensity is multiplied by it before shade_point. Ambient light is never shadowed.
//
// Conventions (the CPU and the GL version follow the same ones):
//  - Light space: clip = light_view_projection * (p, 1); w = clip.w; ndc = clip.xyz / w; the map
//    coordinates are u = ndc.x / 2 + 1/2, v = ndc.y / 2 + 1/2 (texel (x, y) covers [x, x + 1) / size
//    in u, [y, y + 1) / size in v, row y = 0 at the bottom) and the depth d = ndc.z / 2 + 1/2, which is
//    the window depth the depth pass stored (glDepthRange(0, 1)).
//  - The texel of (u, v) is (floor(u size), floor(v size)) (shadow_texel): nearest texel, no
//    filtering in either version, so both read the same stored depth.
//  - The shadow test: lit when d - bias <= stored depth; a stored depth of 1 (nothing drawn there,
//    or the border) never shadows a point of the frustum.
//  - Border rule (07.5, clamp-to-border semantics with border depth 1): a texel outside the map
//    reads depth 1; a point outside the light's frustum is lit: w <= 0 (behind the light), u or v
//    outside [0, 1], d outside [0, 1], or any of them NaN or infinite.
//  - Biases (07.3), by the `bias` parameter: none; constant (d - amount); slope-scaled
//    (d - amount clamp(tan(theta), 1, kMaxSlopeScale), theta the angle between N and L); normal
//    offset (no depth bias; p moves along N by normal_offset_texels texels of the map, in world
//    units at p: p + N k texel_world_size).
//  - PCF (07.4) with radius r: the fraction of lit taps among the (2r + 1)^2 texels centred on the
//    point's texel, each tap one shadow test with the same d and bias; r = 0 is the plain test.
//  - The light's frustum (07.1): directional: orthographic, fitted to the scene's bounding sphere
//    (ShadowBounds); spot: perspective with the spot's outer cone as half the field of view
//    (clamped to [1, 85] degrees), aspect 1, the light's shadow_near and shadow_far.
//
// The GL version (student files shadow_maps.vert / shadow_maps.frag, #version 330 core). The
// framework draws the depth pass itself (a depth-only FBO with a GL_DEPTH_COMPONENT24 texture per
// shadow-casting light: GL_NEAREST, GL_CLAMP_TO_BORDER with border depth 1, compare mode none) with
// the same clip positions as the CPU version; your shaders do the shaded pass. You read the map
// with texelFetch (a manual compare, not sampler2DShadow: texelFetch ignores the wrap mode, so the
// border rule is yours) and do the light-space transform, bias, PCF and the border rule yourself.
//   vertex inputs: layout(location = 0) in vec4 a_clip;      the camera's clip position (pipeline
//                                                            viewport): to gl_Position unchanged
//                  layout(location = 1) in vec3 a_position;  world position
//                  layout(location = 2) in vec3 a_normal;    world normal, unit (or zero)
//                  layout(location = 3) in vec3 a_kd;        the vertex colour
//   uniforms: the lights and material of module 05 (u_eye, u_ka, u_ks, u_shininess, u_has_ambient,
//             u_light_count, u_light_type[], u_light_color[], u_light_intensity[],
//             u_light_position[], u_light_direction[], u_light_inner_degrees[],
//             u_light_outer_degrees[]); int u_light_shadow[i]: the shadow map of light i (0 or 1),
//             -1 when it casts none. Per shadow map j < SHADOW_MAPS: sampler2D u_shadow_map[j]
//             (read with a constant index: GLSL 330 allows no other), mat4 u_shadow_matrix[j] (the
//             light's view-projection), float u_shadow_texel_world[j] (directional: the world size
//             of one texel; spot: its size at distance 1 from the light, to be scaled by the distance
//             along the axis, at least shadow_near), float u_shadow_near[j]; int u_shadow_size (the
//             map size), float u_bias_amount, float u_normal_offset_texels.
//   defines: MAX_LIGHTS 8; SHADOW_MAPS 0, 1 or 2 (0: no map is bound, use no sampler); PCF_RADIUS
//            0..3; BIAS_MODE 0 none, 1 constant, 2 slope-scaled, 3 normal offset; VIEW 0 shaded,
//            1 visibility (grey: the visibility of the first shadow map's light, 1 without one).
//   output: layout(location = 0) out vec4 frag_color, alpha 1.

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/lights.h"

namespace gfxlab::shadow_maps {

/// The largest factor the slope-scaled bias multiplies its amount by (tan(theta) is clamped).
inline constexpr float kMaxSlopeScale = 10.0f;
/// The spot's half field of view in the light's frustum is clamped to [kMinSpotHalfDegrees,
/// kMaxSpotHalfDegrees].
inline constexpr float kMinSpotHalfDegrees = 1.0f;
inline constexpr float kMaxSpotHalfDegrees = 85.0f;
/// The most lights with shadow maps a scene may have (the GL version's samplers).
inline constexpr int kMaxShadowMaps = 2;
/// The largest PCF radius (radius 8: 17 x 17 taps); larger radii are clamped to it.
inline constexpr int kMaxPcfRadius = 8;

/// Which bias the shadow test uses (07.3).
enum class BiasMode { None, Constant, SlopeScaled, NormalOffset };

/// The scene's bounding sphere, which a directional light's orthographic frustum is fitted to
/// (computed by the framework from every world-space vertex, with a 5% margin).
struct ShadowBounds {
  glm::vec3 center{0};
  float radius = 1;  ///< > 0
};

/// A shadow map: the depth the depth pass stored, texel (x, y) at depth[y * size + x] (bottom row first).
struct ShadowMap {
  int size = 0;
  std::vector<float> depth;  ///< size * size window depths in [0, 1]; 1 where nothing was drawn
};

/// One shadow-casting light with its frustum and map: what shadow_visibility needs.
struct ShadowCaster {
  Light light;
  ShadowBounds bounds;
  glm::mat4 view_projection{1.0f};  ///< light_view_projection(light, bounds)
  ShadowMap map;
};

/// How the shadow test is set up (the module's parameters).
struct ShadowSettings {
  BiasMode bias = BiasMode::SlopeScaled;
  float bias_amount = 0.002f;         ///< depth units (constant, slope-scaled)
  float normal_offset_texels = 1.5f;  ///< texels (normal offset)
  int pcf_radius = 0;                 ///< 0..kMaxPcfRadius
};

/// The up vector of the light's view (given, not a task): (0, 1, 0), or (1, 0, 0) when the light's
/// direction is within about 8 degrees of vertical (|direction.y| > 0.99).
glm::vec3 light_up(glm::vec3 direction);

/// 07.1 — The light's view-projection matrix (world to the light's clip space, GL conventions):
///  - directional: view = lookAt(center - 2 r direction, center, light_up(direction)), projection
///    ortho(-r, r, -r, r, r, 3 r) with center and r of `bounds`: the whole bounding sphere inside;
///  - spot: view = lookAt(position, position + direction, light_up(direction)), projection
///    perspective(2 h, 1, shadow_near, shadow_far) with h = clamp(outer_degrees, kMinSpotHalfDegrees,
///    kMaxSpotHalfDegrees) in radians;
///  - ambient and point lights: the identity (they cast no shadows in this module).
glm::mat4 light_view_projection(const Light& light, const ShadowBounds& bounds);

/// 07.1 — The depth pass: draws the triangles (`indices`, three a triangle, into `world_positions`)
/// seen through `view_projection` into a size x size shadow map with the software pipeline
/// (software::draw with the pipeline viewport of a size x size framebuffer, geometry/pipeline.h
/// to_pipeline_clip; depth test LESS, Unorm24, no culling, no varyings, depth only: into a
/// Framebuffer::depth_only(size, size)), and returns the depth buffer as the map (every texel 1
/// where nothing was drawn). size >= 1.
ShadowMap render_shadow_map(const std::vector<glm::vec3>& world_positions,
                            const std::vector<std::uint32_t>& indices, const glm::mat4& view_projection,
                            int size);

/// 07.2 — World point `p` in light space: (u, v, d, w) as the conventions above (no special
/// cases: w = 0 gives infinities or NaN, which inside_light_frustum rejects).
glm::vec4 to_light_space(const glm::mat4& view_projection, glm::vec3 p);

/// 07.2 — The texel of map coordinates `uv` in a size x size map: (floor(u size), floor(v size)),
/// each first clamped to [-1, size] (as floats, so huge coordinates cannot overflow an int; NaN
/// gives -1): a coordinate outside the map stays outside.
glm::ivec2 shadow_texel(glm::vec2 uv, int size);

/// 07.2 — The shadow test at texel (x, y): lit (true) when depth - bias <= stored_depth(map, x, y).
bool shadow_test(const ShadowMap& map, int x, int y, float depth, float bias);

/// 07.3 — The depth bias for N·L = `n_dot_l` (N and L unit): None and NormalOffset 0; Constant
/// `amount`; SlopeScaled amount * clamp(tan(theta), 1, kMaxSlopeScale) with cos(theta) = n_dot_l
/// (tan(theta) = sqrt(1 - c^2) / c; n_dot_l <= 0 or NaN gives the clamp's top, kMaxSlopeScale).
float shadow_bias(BiasMode mode, float amount, float n_dot_l);

/// 07.3 — The world-space size of one shadow-map texel at world point `p`: directional 2 r / size
/// (r = bounds.radius); spot 2 max(a, shadow_near) tan(h) / size, with a = dot(p - position,
/// direction) the distance along the axis and h as in light_view_projection; 0 for other lights
/// and for size < 1.
float texel_world_size(const Light& light, const ShadowBounds& bounds, glm::vec3 p, int size);

/// 07.3 — Normal offset: p + n * texels * texel_size (n unit, or zero: then p itself).
glm::vec3 normal_offset_point(glm::vec3 p, glm::vec3 n, float texels, float texel_size);

/// 07.4 — Percentage-closer filtering: the fraction of lit taps (shadow_test with `depth` and
/// `bias`) among the (2 r + 1)^2 texels centred on shadow_texel(uv, map.size), r = clamp(radius,
/// 0, kMaxPcfRadius). Taps outside the map read the border (07.5). Radius 0 is the plain test (0 or 1).
float pcf_visibility(const ShadowMap& map, glm::vec2 uv, float depth, float bias, int radius);

/// 07.5 — The depth stored at texel (x, y), or 1 (the border depth) outside the map (x or y < 0 or
/// >= size), also for an empty map.
float stored_depth(const ShadowMap& map, int x, int y);

/// 07.5 — True when light-space point (u, v, d, w) (to_light_space) is inside the light's
/// frustum: every component finite, w > 0, and u, v, d each in [0, 1].
bool inside_light_frustum(glm::vec4 light_space);

/// 07.5 — The visibility of world point `p` with normal `n` (any length) for `caster`'s light, in
/// [0, 1]: N = shading::safe_normalize(n); L = -direction (directional) or
/// safe_normalize(position - p) (spot); the bias of settings.bias for N·L (07.3); with normal
/// offset, p first moves by normal_offset_point(p, N, normal_offset_texels, texel_world_size at p);
/// then to_light_space; outside the frustum (or NaN) 1; else pcf_visibility with settings.pcf_radius.
float shadow_visibility(const ShadowCaster& caster, glm::vec3 p, glm::vec3 n, const ShadowSettings& settings);

}  // namespace gfxlab::shadow_maps

#pragma once
// Module 05 — Shading. The student's contract: the functions declared here are the ones you write,
// in assignments/05_shading/ (C++ for the CPU version), together with the GL version's shaders
// shading.vert, shading.frag and lighting.glsl in the same folder. Do not change this file.
//
// The CPU version draws with your rasterizer of modules 02-04
// (framework/modules/software_pipeline/pipeline.h): a bug there shows up here too.
//
// The lighting model (world space, linear RGB), as in the notes:
//   colour = sum over ambient lights of ka * radiance
//          + sum over the other lights of diffuse(kd, N, L, radiance) + specular(ks, s, N, L, V, radiance)
// with N the unit surface normal, L the unit vector towards the light, V the unit vector towards the
// eye (the scene camera's eye), kd the object's vertex colour, ka the material's ambient colour (kd
// when the material gives none), ks its specular colour and s its shininess.
//
// Edge-case rules (the CPU and the GL version follow the same ones):
//  - N·L <= 0: the light is behind the surface; it adds no diffuse and no specular.
//  - x^0 = 1 for shininess 0, also for x = 0 (GLSL's pow(0, 0) is undefined: the shader tests
//    shininess == 0 itself and uses 1).
//  - Normals are normalised with safe_normalize: a zero-length, NaN or infinite normal becomes the
//    zero vector, and a point with a zero normal is lit by the ambient lights only (never NaN).
//  - Point and spot lights fall off as 1 / max(d^2, kMinDistanceSquared): a light on the surface
//    (d -> 0) stays finite. At d = 0 exactly the direction to the light is zero: ambient only.
//  - A light's radiance is clamped to at most kMaxRadiance per channel, so sums stay finite.
//  - The output rule (shade_point's result): each channel clamped to [0, 1]; NaN gives 0, +inf 1.
//  - Back faces are culled in both versions (glCullFace(GL_BACK); surfaces are one-sided and CCW
//    is the front, as the meshes are made). A mirroring model matrix is not supported.
//
// Shading modes (05.5):
//  - Flat: one colour per triangle: shade_point at the triangle's last corner (GL's provoking
//    vertex) with the face normal (face_normal of the object-space corners, through the normal
//    matrix). GL: un-indexed triangles carrying the face normal, colour passed with `flat`.
//  - Gouraud: shade_point at every vertex with its vertex normal; the colours are interpolated
//    (perspective-correct).
//  - Phong: world position, world normal and kd are interpolated (perspective-correct); shade_point
//    at every pixel (it renormalises N).
// Meshes without vertex normals (inline triangles) have zero vertex normals: ambient only in
// Gouraud and Phong mode, face normals in flat mode.
//
// The GL version (student files shading.vert / shading.frag, #version 330 core, and lighting.glsl):
//   lighting.glsl holds the lighting model (its uniforms, safe_normalize, the light types) and
//     vec3 shade_point_visible(vec3 position, vec3 normal, vec3 kd, float visibility[MAX_LIGHTS]):
//   shade_point's colour with each light's radiance times visibility[i] (1: fully lit, 0: in shadow;
//   module 07 passes its shadow maps' visibilities); the given shade_point(position, normal, kd) is
//   shade_point_visible with every light at 1. The framework puts lighting.glsl into both stages after
//   the #version line and the defines, so both call the one model; module 07's fragment shader gets it
//   too (with BLINN_PHONG 1). Compile errors in it name lighting.glsl and its own line.
//   vertex inputs: layout(location = 0) in vec4 a_clip;         the framework's clip position (pipeline
//                                                               viewport): write it to gl_Position unchanged
//                  layout(location = 1) in vec3 a_position;     object space
//                  layout(location = 2) in vec3 a_normal;       object space vertex normal (may be zero)
//                  layout(location = 3) in vec3 a_face_normal;  object space unit face normal (flat)
//                  layout(location = 4) in vec3 a_kd;           the vertex colour
//   The triangles are drawn un-indexed (three vertices each), so the last vertex of each triangle is
//   the provoking vertex.
//   uniforms: mat4 u_model; vec3 u_eye; vec3 u_ka; vec3 u_ks; float u_shininess; bool u_has_ambient
//             (false: ka = kd); int u_light_count (<= MAX_LIGHTS); and per light i < u_light_count:
//             int u_light_type[i] (0 ambient, 1 directional, 2 point, 3 spot); vec3 u_light_color[i];
//             float u_light_intensity[i]; vec3 u_light_position[i]; vec3 u_light_direction[i] (unit,
//             the way the light travels); float u_light_inner_degrees[i], u_light_outer_degrees[i].
//   defines: MAX_LIGHTS 8; SHADING_MODE 0 (flat), 1 (Gouraud) or 2 (Phong); BLINN_PHONG 0 or 1.
//   output: layout(location = 0) out vec4 frag_color, alpha 1.
//   The normal matrix is computed in the vertex shader: transpose(inverse(mat3(u_model))), zero
//   when determinant(mat3(u_model)) == 0.

#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/lights.h"

namespace gfxlab::shading {

/// The smallest d^2 a point or spot light's falloff divides by (d = 0.01 world units).
inline constexpr float kMinDistanceSquared = 1e-4f;
/// The largest radiance a light delivers, per channel (keeps sums of products finite in float).
inline constexpr float kMaxRadiance = 1e30f;
/// The most lights a scene may have (the GL version's uniform arrays).
inline constexpr int kMaxLights = 8;

/// Which specular term the lights add.
enum class SpecularModel { Phong, BlinnPhong };

/// Where the lighting model is evaluated (05.5).
enum class ShadingMode { Flat, Gouraud, Phong };

/// A point of a surface to shade, in world space.
struct SurfacePoint {
  glm::vec3 position{0};  ///< world position
  glm::vec3 normal{0};    ///< world normal, any length (shade_point normalises it with safe_normalize)
  glm::vec3 kd{0};        ///< diffuse colour (the vertex colour)
  glm::vec3 ka{0};        ///< ambient colour
  glm::vec3 ks{0};        ///< specular colour
  float shininess = 32;   ///< the specular exponent, >= 0
};

/// What reaches a point from one light (05.4).
struct LightArrival {
  glm::vec3 to_light{0};  ///< unit vector from the point towards the light; zero for ambient light
                          ///< and for a point or spot light exactly at the point
  glm::vec3 radiance{0};  ///< color * intensity (/ max(d^2, kMinDistanceSquared), * spot cone),
                          ///< each channel clamped to [0, kMaxRadiance]
};

/// `v` / |v|, or the zero vector when v is zero-length (dot(v, v) <= 1e-30), NaN or infinite.
/// Given (not a task): the framework and the GLSL use the same rule.
glm::vec3 safe_normalize(glm::vec3 v);

/// 05.1 — Lambertian diffuse: kd * max(0, N·L) * radiance (per channel). `n` and `l` are unit
/// vectors (or zero). N·L <= 0 gives black.
glm::vec3 diffuse(glm::vec3 kd, glm::vec3 n, glm::vec3 l, glm::vec3 radiance);

/// 05.2 — Phong specular: ks * max(0, R·V)^shininess * radiance, with R = 2 (N·L) N - L the
/// reflection of L about N. Black when N·L <= 0 (light behind the surface). x^0 = 1 (also for
/// x = 0). `n`, `l`, `v` are unit vectors (or zero).
glm::vec3 phong_specular(glm::vec3 ks, float shininess, glm::vec3 n, glm::vec3 l, glm::vec3 v,
                         glm::vec3 radiance);

/// 05.3 — Blinn-Phong specular: ks * max(0, N·H)^shininess * radiance, with the half vector
/// H = safe_normalize(L + V). Black when N·L <= 0. x^0 = 1 (also for x = 0).
glm::vec3 blinn_phong_specular(glm::vec3 ks, float shininess, glm::vec3 n, glm::vec3 l, glm::vec3 v,
                               glm::vec3 radiance);

/// 05.4 — The light arriving at world point `point` from `light`:
///  - ambient: to_light zero, radiance color * intensity;
///  - directional: to_light = -direction, radiance color * intensity;
///  - point: to_light = safe_normalize(position - point), radiance color * intensity / max(d^2,
///    kMinDistanceSquared) with d = |position - point|;
///  - spot: as a point light, times the cone factor: with c = dot(-to_light, direction) (the cosine
///    of the angle from the axis), c_in = cos(inner_degrees), c_out = cos(outer_degrees):
///    t = clamp((c - c_out) / (c_in - c_out), 0, 1), factor t^2 (3 - 2t) (smoothstep); when
///    c_in <= c_out (inner == outer) the edge is hard: factor 1 for c >= c_out, else 0.
///    A spot exactly at the point (to_light zero) gives factor 0.
/// Every radiance channel is then clamped to [0, kMaxRadiance].
LightArrival light_arriving(const Light& light, glm::vec3 point);

/// 05.3 — The colour of `surface` seen from `eye` under `lights`: the model at the top of this file
/// (ambient lights: ka * radiance; the others: diffuse + the `model` specular), with
/// N = safe_normalize(surface.normal) (zero: ambient only), V = safe_normalize(eye - position), and
/// the output rule: every channel clamped to [0, 1], NaN giving 0.
glm::vec3 shade_point(const SurfacePoint& surface, glm::vec3 eye, const std::vector<Light>& lights,
                      SpecularModel model);

/// 05.5 — The normal matrix of an affine `model` matrix: the inverse transpose of its upper 3x3,
/// so normals stay perpendicular to the surface under non-uniform scale. The zero matrix when the
/// upper 3x3 is singular (determinant 0) or not finite.
glm::mat3 normal_matrix(const glm::mat4& model);

/// 05.5 — The unit normal of triangle a, b, c (counter-clockwise seen from the front):
/// safe_normalize(cross(b - a, c - a)); zero for a degenerate triangle.
glm::vec3 face_normal(glm::vec3 a, glm::vec3 b, glm::vec3 c);

}  // namespace gfxlab::shading

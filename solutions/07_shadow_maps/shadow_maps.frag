#version 330 core
// Module 07 — the GL version's fragment shader (student file); see framework/contracts/shadow_maps.h.
// The lighting is your module 05's lighting.glsl (Blinn-Phong); the shadow part is yours (07.6):
// for each light with a shadow map, the light-space transform, the bias (or normal offset), the
// border rule and PCF, read with texelFetch (a manual compare), as the CPU version does.

layout(location = 0) out vec4 frag_color;

// The lighting model is your module 05's lighting.glsl, which the framework puts before this file
// (with BLINN_PHONG 1): its uniforms, safe_normalize and shade_point_visible.

// ---- The shadow maps (07.6). Uniforms and defines as in framework/contracts/shadow_maps.h.
const float kMaxSlopeScale = 10.0;

uniform int u_light_shadow[MAX_LIGHTS];  // the light's shadow map, -1 for none
#if SHADOW_MAPS > 0
uniform sampler2D u_shadow_map[SHADOW_MAPS];
uniform mat4 u_shadow_matrix[SHADOW_MAPS];
uniform float u_shadow_texel_world[SHADOW_MAPS];
uniform float u_shadow_near[SHADOW_MAPS];
#endif
uniform int u_shadow_size;
uniform float u_bias_amount;
uniform float u_normal_offset_texels;

in vec3 v_position;
in vec3 v_normal;
in vec3 v_kd;

bool finite(float x) {
  return !isnan(x) && !isinf(x);
}

// 07.2 / 07.5 The texel of map coordinate c: floor(c size), clamped to [-1, size] first; NaN -1.
int shadow_texel(float c) {
  float t = floor(c * float(u_shadow_size));
  if (!(t >= -1.0)) return -1;
  return int(min(t, float(u_shadow_size)));
}

// 07.5 The stored depth, or the border depth 1 outside the map (texelFetch ignores the wrap mode).
float stored_depth(sampler2D map, ivec2 t) {
  if (t.x < 0 || t.y < 0 || t.x >= u_shadow_size || t.y >= u_shadow_size) return 1.0;
  return texelFetch(map, t, 0).r;
}

// 07.3 The depth bias for N.L.
float shadow_bias(float n_dot_l) {
#if BIAS_MODE == 1
  return u_bias_amount;
#elif BIAS_MODE == 2
  if (!(n_dot_l > 0.0)) return u_bias_amount * kMaxSlopeScale;
  float c = min(n_dot_l, 1.0);
  return u_bias_amount * clamp(sqrt(1.0 - c * c) / c, 1.0, kMaxSlopeScale);
#else
  return 0.0;
#endif
}

// 07.2-07.5 The visibility of world point p with normal `normal` for light `light` and its map.
float shadow_visibility(sampler2D map, mat4 light_matrix, float texel_world, float near, int light, vec3 p,
                        vec3 normal) {
  vec3 n = safe_normalize(normal);
  vec3 to_light = u_light_type[light] == 3 ? safe_normalize(u_light_position[light] - p) : -u_light_direction[light];
  float bias = shadow_bias(dot(n, to_light));
#if BIAS_MODE == 3
  float texel = texel_world;
  if (u_light_type[light] == 3) texel *= max(dot(p - u_light_position[light], u_light_direction[light]), near);
  p = p + n * (u_normal_offset_texels * texel);
#endif
  vec4 clip = light_matrix * vec4(p, 1.0);
  vec3 s = (clip.xyz / clip.w) * 0.5 + 0.5;
  if (!finite(clip.w) || !finite(s.x) || !finite(s.y) || !finite(s.z) || !(clip.w > 0.0)) return 1.0;
  if (any(lessThan(s, vec3(0.0))) || any(greaterThan(s, vec3(1.0)))) return 1.0;
  ivec2 centre = ivec2(shadow_texel(s.x), shadow_texel(s.y));
  int lit = 0;
  for (int dy = -PCF_RADIUS; dy <= PCF_RADIUS; ++dy)
    for (int dx = -PCF_RADIUS; dx <= PCF_RADIUS; ++dx)
      if (s.z - bias <= stored_depth(map, centre + ivec2(dx, dy))) ++lit;
  return float(lit) / float((2 * PCF_RADIUS + 1) * (2 * PCF_RADIUS + 1));
}

void main() {
  float visibility[MAX_LIGHTS];
  for (int i = 0; i < MAX_LIGHTS; ++i) visibility[i] = 1.0;
  float first = 1.0;  // the first shadow map's light (VIEW 1)
#if SHADOW_MAPS > 0
  for (int i = 0; i < u_light_count; ++i) {
    if (u_light_shadow[i] == 0) {
      visibility[i] = shadow_visibility(u_shadow_map[0], u_shadow_matrix[0], u_shadow_texel_world[0],
                                        u_shadow_near[0], i, v_position, v_normal);
      first = visibility[i];
    }
#if SHADOW_MAPS > 1
    if (u_light_shadow[i] == 1)
      visibility[i] = shadow_visibility(u_shadow_map[1], u_shadow_matrix[1], u_shadow_texel_world[1],
                                        u_shadow_near[1], i, v_position, v_normal);
#endif
  }
#endif
#if VIEW == 1
  frag_color = vec4(vec3(first), 1.0);
#else
  frag_color = vec4(shade_point_visible(v_position, v_normal, v_kd, visibility), 1.0);
#endif
}

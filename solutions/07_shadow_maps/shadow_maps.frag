#version 330 core
// Module 07 — the GL version's fragment shader (student file); see framework/contracts/shadow_maps.h.
// The lighting model of module 05 is given below (Blinn-Phong); the shadow part is yours (07.6):
// for each light with a shadow map, the light-space transform, the bias (or normal offset), the
// border rule and PCF, read with texelFetch (a manual compare), as the CPU version does.

layout(location = 0) out vec4 frag_color;

// ---- The lighting model of module 05 (given: GLSL 330 has no #include), Blinn-Phong, with one
// change: shade_point takes each light's visibility (1 for lights without a shadow map).
const float kMinDistanceSquared = 1e-4;
const float kMaxRadiance = 1e30;

uniform vec3 u_eye;
uniform vec3 u_ka;
uniform vec3 u_ks;
uniform float u_shininess;
uniform bool u_has_ambient;
uniform int u_light_count;
uniform int u_light_type[MAX_LIGHTS];  // 0 ambient, 1 directional, 2 point, 3 spot
uniform vec3 u_light_color[MAX_LIGHTS];
uniform float u_light_intensity[MAX_LIGHTS];
uniform vec3 u_light_position[MAX_LIGHTS];
uniform vec3 u_light_direction[MAX_LIGHTS];  // unit, the way the light travels
uniform float u_light_inner_degrees[MAX_LIGHTS];
uniform float u_light_outer_degrees[MAX_LIGHTS];

// v / |v|, or zero for a zero-length, NaN or infinite v.
vec3 safe_normalize(vec3 v) {
  float len2 = dot(v, v);
  if (!(len2 > 1e-30) || !(len2 < 3.0e38)) return vec3(0.0);
  return v / sqrt(len2);
}

// x^s with x^0 = 1, also for x = 0 (pow(0, 0) is undefined in GLSL).
float specular_power(float x, float shininess) {
  return shininess == 0.0 ? 1.0 : pow(x, shininess);
}

// 05.1 Lambertian diffuse.
vec3 diffuse(vec3 kd, vec3 n, vec3 l, vec3 radiance) {
  float n_dot_l = dot(n, l);
  if (!(n_dot_l > 0.0)) return vec3(0.0);
  return kd * n_dot_l * radiance;
}

// 05.3 Blinn-Phong specular.
vec3 blinn_phong_specular(vec3 ks, float shininess, vec3 n, vec3 l, vec3 v, vec3 radiance) {
  if (!(dot(n, l) > 0.0)) return vec3(0.0);
  vec3 h = safe_normalize(l + v);
  return ks * specular_power(max(0.0, dot(n, h)), shininess) * radiance;
}

// 05.4 The light arriving at `point` from light i: the direction towards it and its radiance.
void light_arriving(int i, vec3 point, out vec3 to_light, out vec3 radiance) {
  vec3 emitted = u_light_color[i] * u_light_intensity[i];
  int type = u_light_type[i];
  to_light = vec3(0.0);
  radiance = emitted;
  if (type == 1) {
    to_light = -u_light_direction[i];
  } else if (type >= 2) {
    vec3 d = u_light_position[i] - point;
    float d2 = dot(d, d);
    to_light = safe_normalize(d);
    radiance = emitted / max(d2, kMinDistanceSquared);
    if (type == 3) {
      float c = dot(-to_light, u_light_direction[i]);
      float c_in = cos(radians(u_light_inner_degrees[i]));
      float c_out = cos(radians(u_light_outer_degrees[i]));
      float factor;
      if (c_in <= c_out) {
        factor = c >= c_out ? 1.0 : 0.0;
      } else {
        float t = clamp((c - c_out) / (c_in - c_out), 0.0, 1.0);
        factor = t * t * (3.0 - 2.0 * t);
      }
      if (to_light == vec3(0.0)) factor = 0.0;
      radiance *= factor;
    }
  }
  radiance = vec3(radiance.r > 0.0 ? min(radiance.r, kMaxRadiance) : 0.0,
                  radiance.g > 0.0 ? min(radiance.g, kMaxRadiance) : 0.0,
                  radiance.b > 0.0 ? min(radiance.b, kMaxRadiance) : 0.0);
}

float output_channel(float c) {
  return c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0;
}

// 05.3 The colour of a surface point: ambient + diffuse + specular over all lights, clamped to [0, 1].
vec3 shade_point(vec3 position, vec3 normal, vec3 kd, float visibility[MAX_LIGHTS]) {
  vec3 ka = u_has_ambient ? u_ka : kd;
  vec3 n = safe_normalize(normal);
  vec3 v = safe_normalize(u_eye - position);
  vec3 color = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    vec3 l, radiance;
    light_arriving(i, position, l, radiance);
    radiance *= visibility[i];
    if (u_light_type[i] == 0) {
      color += ka * radiance;
      continue;
    }
    color += diffuse(kd, n, l, radiance);
    color += blinn_phong_specular(u_ks, u_shininess, n, l, v, radiance);
  }
  return vec3(output_channel(color.r), output_channel(color.g), output_channel(color.b));
}
// ---- end of the lighting model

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
  frag_color = vec4(shade_point(v_position, v_normal, v_kd, visibility), 1.0);
#endif
}

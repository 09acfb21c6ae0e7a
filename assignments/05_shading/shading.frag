#version 330 core
// Module 05 — the GL version's fragment shader (your file); see framework/modules/shading.h.
// Flat and Gouraud: the colour the vertex shader computed; Phong: the lighting model per pixel
// with the interpolated position, normal (renormalised by shade_point) and kd.

layout(location = 0) out vec4 frag_color;

// ---- The lighting model (05.6: the same as your C++ 05.1-05.4, in GLSL; it appears in both
// shading.vert and shading.frag since GLSL 330 has no #include: write it once, copy it).
// Rules as in framework/modules/shading.h.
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

// v / |v|, or zero for a zero-length, NaN or infinite v (given).
vec3 safe_normalize(vec3 v) {
  float len2 = dot(v, v);
  if (!(len2 > 1e-30) || !(len2 < 3.0e38)) return vec3(0.0);
  return v / sqrt(len2);
}

// 05.6 The colour of a surface point: ambient + diffuse + specular over all lights (BLINN_PHONG
// picks the specular term), every channel clamped to [0, 1]. Avoid pow(0, 0): shininess 0 gives 1.
vec3 shade_point(vec3 position, vec3 normal, vec3 kd) {
  // TODO(05.6): for each light i < u_light_count: its direction and radiance (05.4's rules), then
  // ka * radiance (ambient) or diffuse + specular. The placeholder is the unlit diffuse colour.
  return kd;
}
// ---- end of the lighting model

#if SHADING_MODE == 0
flat in vec3 v_color;
#elif SHADING_MODE == 1
in vec3 v_color;
#else
in vec3 v_position;
in vec3 v_normal;
in vec3 v_kd;
#endif

void main() {
  // TODO(05.6): Phong mode shades here, per pixel; flat and Gouraud pass the vertex colour on.
#if SHADING_MODE == 2
  frag_color = vec4(shade_point(v_position, v_normal, v_kd), 1.0);
#else
  frag_color = vec4(v_color, 1.0);
#endif
}

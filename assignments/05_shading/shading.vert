#version 330 core
// Module 05 — the GL version's vertex shader (your file). The inputs, uniforms and defines are
// documented in framework/modules/shading.h. The clip position is the framework's (the very numbers
// the CPU version rasterizes): write it to gl_Position unchanged.
// SHADING_MODE 0 flat: the colour at each vertex with the face normal, passed `flat` (the last
// vertex of a triangle, GL's provoking vertex, gives it); 1 Gouraud: the colour at each vertex with
// its normal, interpolated; 2 Phong: world position, normal and kd for the fragment shader.
layout(location = 0) in vec4 a_clip;
layout(location = 1) in vec3 a_position;
layout(location = 2) in vec3 a_normal;
layout(location = 3) in vec3 a_face_normal;
layout(location = 4) in vec3 a_kd;

uniform mat4 u_model;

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
flat out vec3 v_color;
#elif SHADING_MODE == 1
out vec3 v_color;
#else
out vec3 v_position;
out vec3 v_normal;
out vec3 v_kd;
#endif

// 05.6 The normal matrix: the inverse transpose of the model's upper 3x3 (zero when singular).
mat3 normal_matrix(mat4 model) {
  // TODO(05.6): transpose(inverse(...)), mat3(0.0) when the determinant is 0. Placeholder: the upper 3x3.
  return mat3(model);
}

void main() {
  gl_Position = a_clip;
  // TODO(05.6): the world position (u_model), the world normals (normal_matrix), and per mode: the
  // flat colour with the face normal, the Gouraud colour with the vertex normal, or the Phong
  // fragment shader's inputs. The placeholder passes the unlit colour.
#if SHADING_MODE == 0 || SHADING_MODE == 1
  v_color = shade_point(a_position, a_normal, a_kd);
#else
  v_position = a_position;
  v_normal = a_normal;
  v_kd = a_kd;
#endif
}

#version 330 core
// Module 05 — the GL version's vertex shader (student file). The inputs, uniforms and defines are
// documented in framework/contracts/shading.h. The clip position is the framework's (the very numbers
// the CPU version rasterizes): it goes to gl_Position unchanged.
// SHADING_MODE 0 flat: the colour at each vertex with the face normal, passed `flat` (the last
// vertex of a triangle, GL's provoking vertex, gives it); 1 Gouraud: the colour at each vertex with
// its normal, interpolated; 2 Phong: world position, normal and kd for the fragment shader.
layout(location = 0) in vec4 a_clip;
layout(location = 1) in vec3 a_position;
layout(location = 2) in vec3 a_normal;
layout(location = 3) in vec3 a_face_normal;
layout(location = 4) in vec3 a_kd;

uniform mat4 u_model;

// The lighting model (uniforms, light_arriving, shade_point ...) is lighting.glsl, which the
// framework puts before this file.

#if SHADING_MODE == 0
flat out vec3 v_color;
#elif SHADING_MODE == 1
out vec3 v_color;
#else
out vec3 v_position;
out vec3 v_normal;
out vec3 v_kd;
#endif

// 05.5 The normal matrix: the inverse transpose of the model's upper 3x3 (zero when singular).
mat3 normal_matrix(mat4 model) {
  mat3 upper = mat3(model);
  float det = determinant(upper);
  if (det == 0.0 || !(abs(det) < 3.0e38)) return mat3(0.0);
  return transpose(inverse(upper));
}

void main() {
  gl_Position = a_clip;
  vec3 world_position = (u_model * vec4(a_position, 1.0)).xyz;
  mat3 to_world = normal_matrix(u_model);
#if SHADING_MODE == 0
  v_color = shade_point(world_position, to_world * a_face_normal, a_kd);
#elif SHADING_MODE == 1
  v_color = shade_point(world_position, to_world * a_normal, a_kd);
#else
  v_position = world_position;
  v_normal = safe_normalize(to_world * a_normal);
  v_kd = a_kd;
#endif
}

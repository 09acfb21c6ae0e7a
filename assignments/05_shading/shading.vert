#version 330 core
// Module 05 — the GL version's vertex shader (your file). The inputs, uniforms, defines and what each
// SHADING_MODE does: framework/contracts/shading.h.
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

// 05.6 The normal matrix, as contracts/shading.h says for the GL version.
mat3 normal_matrix(mat4 model) {
  // TODO(05.6): the normal matrix of contracts/shading.h's GL version; placeholder: the upper 3x3.
  return mat3(model);
}

void main() {
  gl_Position = a_clip;
  // TODO(05.6): world position and normals, then the flat, Gouraud or Phong outputs of SHADING_MODE.
#if SHADING_MODE == 0 || SHADING_MODE == 1
  v_color = shade_point(a_position, a_normal, a_kd);
#else
  v_position = a_position;
  v_normal = a_normal;
  v_kd = a_kd;
#endif
}

#version 330 core
// Module 05 — the GL version's fragment shader (student file); see framework/contracts/shading.h.
// Flat and Gouraud: the colour the vertex shader computed; Phong: the lighting model per pixel
// with the interpolated position, normal (renormalised by shade_point) and kd.

layout(location = 0) out vec4 frag_color;

// The lighting model (uniforms, light_arriving, shade_point ...) is lighting.glsl, which the
// framework puts before this file.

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
#if SHADING_MODE == 2
  frag_color = vec4(shade_point(v_position, v_normal, v_kd), 1.0);
#else
  frag_color = vec4(v_color, 1.0);
#endif
}

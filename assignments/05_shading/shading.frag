#version 330 core
// Module 05 — the GL version's fragment shader (your file); see framework/contracts/shading.h for
// what each SHADING_MODE does.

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
  // TODO(05.6): Phong mode shades here, per pixel; flat and Gouraud pass the vertex colour on.
#if SHADING_MODE == 2
  frag_color = vec4(shade_point(v_position, v_normal, v_kd), 1.0);
#else
  frag_color = vec4(v_color, 1.0);
#endif
}

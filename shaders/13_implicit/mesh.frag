#version 330 core
// Module 13: the marching-cubes mesh lit by module 05's lighting.glsl (the prelude).
in vec3 v_position;
in vec3 v_normal;
uniform vec3 u_kd;
layout(location = 0) out vec4 frag_color;

void main() {
  frag_color = vec4(shade_point(v_position, v_normal, u_kd), 1.0);
}

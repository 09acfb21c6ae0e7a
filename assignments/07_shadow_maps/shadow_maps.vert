#version 330 core
// Module 07 — the GL version's vertex shader (student file; given, no task in it). The inputs are
// documented in framework/contracts/shadow_maps.h: the framework's clip position goes to gl_Position
// unchanged, and the world position, normal and kd go to the fragment shader.
layout(location = 0) in vec4 a_clip;
layout(location = 1) in vec3 a_position;
layout(location = 2) in vec3 a_normal;
layout(location = 3) in vec3 a_kd;

out vec3 v_position;
out vec3 v_normal;
out vec3 v_kd;

void main() {
  gl_Position = a_clip;
  v_position = a_position;
  v_normal = a_normal;
  v_kd = a_kd;
}

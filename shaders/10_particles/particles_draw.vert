#version 330 core
// Module 10 — the framework's drawing shader (not a student file): the particles' spheres, the
// cloth and the colliders, already in world space, with a world normal and a colour a vertex.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
uniform mat4 u_clip_from_world;
out vec3 v_normal;
out vec3 v_color;

void main() {
  gl_Position = u_clip_from_world * vec4(a_position, 1.0);
  v_normal = a_normal;
  v_color = a_color;
}

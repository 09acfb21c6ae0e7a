#version 330 core
// Module 11 — the framework's drawing shader (not a student file): the welded mesh in world space,
// each corner with the student's vertex normal (11.3), its colour, its barycentric corner and its
// triangle's three edge kinds (modules/11_meshes/pipeline.h EdgeKind of the edge opposite corner 0,
// 1 and 2). Every output is interpolated linearly in the window (noperspective), as the CPU
// version's software pipeline does (ScreenSpace).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
layout(location = 3) in vec3 a_barycentric;
layout(location = 4) in vec3 a_edge_kinds;
uniform mat4 u_clip_from_world;
noperspective out vec3 v_normal;
noperspective out vec3 v_color;
noperspective out vec3 v_barycentric;
flat out ivec3 v_edge_kinds;

void main() {
  gl_Position = u_clip_from_world * vec4(a_position, 1.0);
  v_normal = a_normal;
  v_color = a_color;
  v_barycentric = a_barycentric;
  v_edge_kinds = ivec3(round(a_edge_kinds));
}

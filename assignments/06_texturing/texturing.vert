#version 330 core
// Module 06 — the GL version's vertex shader (your file). Inputs: framework/contracts/texturing.h.

layout(location = 0) in vec4 a_clip;    // the framework's clip position (pipeline viewport)
layout(location = 1) in vec3 a_object;  // object-space position
layout(location = 2) in vec2 a_uv;      // the mesh's texture coordinate
layout(location = 3) in vec3 a_normal;  // world-space unit normal
layout(location = 4) in vec3 a_world;   // world-space position
layout(location = 5) in vec4 a_color;   // the vertex colour kd

out vec3 v_object;
out vec2 v_uv;
// TODO(06.2): also pass the object position and uv `noperspective`, for u_screen_space.
out vec3 v_normal;
out vec3 v_world;
out vec4 v_color;

void main() {
  gl_Position = a_clip;  // unchanged, so both versions rasterize the same numbers
  v_object = a_object;
  v_uv = a_uv;
  v_normal = a_normal;
  v_world = a_world;
  v_color = a_color;
}

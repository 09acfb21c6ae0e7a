#version 330 core
// Module 06 — the GL version's fragment shader (your file). Inputs and uniforms:
// framework/contracts/texturing.h. The framework sets the textures' filter and wrap modes.

in vec3 v_object;
in vec2 v_uv;
in vec3 v_normal;
in vec3 v_world;
in vec4 v_color;

uniform int u_projection;  // 0 mesh, 1 planar, 2 cylindrical, 3 spherical
uniform vec2 u_uv_scale;
uniform ivec2 u_atlas;     // columns, rows; 0 0: not an atlas
uniform bool u_has_texture;
uniform sampler2D u_texture;
uniform bool u_screen_space;
uniform bool u_has_environment;
uniform samplerCube u_environment;
uniform float u_reflectivity;
uniform vec3 u_eye;

layout(location = 0) out vec4 o_color;

void main() {
  // TODO(06.1): with u_has_texture, kd * texel at uv (06.1's, atlas cell gl_PrimitiveID / 2, * u_uv_scale).
  // TODO(06.2): use the noperspective inputs when u_screen_space is set.
  // TODO(06.6): mix env(R) in by u_reflectivity, R = reflect_direction(normalize(v_world - u_eye), N).
  o_color = vec4(v_color.rgb, 1.0);  // the vertex colour alone: untextured
}

#version 330 core
// Module 06 — the GL version's fragment shader (your file). Inputs and uniforms:
// framework/modules/texturing.h. The framework sets the textures' filter and wrap modes.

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
  // TODO(06.1): when u_has_texture, compute the uv (the mesh's, or 06.1's projection of v_object as in
  // your C++; the atlas cell gl_PrimitiveID / 2 when u_atlas.x > 0), scale it by u_uv_scale and multiply
  // the colour by texture(u_texture, uv).
  // TODO(06.2): use the noperspective inputs when u_screen_space is set.
  // TODO(06.6): when u_has_environment, mix in texture(u_environment, R) by u_reflectivity, with R the
  // reflection of the view direction normalize(v_world - u_eye) about the normal (a zero normal: R = I).
  o_color = vec4(v_color.rgb, 1.0);  // the vertex colour alone: untextured
}

#version 330 core
// Module 06 — the GL version's fragment shader (reference solution). Inputs and uniforms:
// framework/contracts/texturing.h. The framework sets the textures' filter and wrap modes.

in vec3 v_object;
in vec2 v_uv;
noperspective in vec3 v_object_screen;
noperspective in vec2 v_uv_screen;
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

const float PI = 3.14159265358979;

// 06.1: longitude / 2 pi in [0, 1), 0 on +x, growing towards -z; 0 on the axis.
float longitude_u(vec3 p) {
  if (p.x == 0.0 && p.z == 0.0) return 0.0;
  float u = atan(-p.z, p.x) / (2.0 * PI);
  if (u < 0.0) u += 1.0;
  return u >= 1.0 ? 0.0 : u;
}

// 06.1: the uv of a projection (or the mesh's own).
vec2 projected_uv(vec3 p, vec2 mesh_uv) {
  if (u_projection == 1) return p.xy + 0.5;
  if (u_projection == 2) return vec2(longitude_u(p), p.y + 0.5);
  if (u_projection == 3) {
    float r = length(p);
    if (!(r > 0.0)) return vec2(0.0, 0.5);
    return vec2(longitude_u(p), asin(clamp(p.y / r, -1.0, 1.0)) / PI + 0.5);
  }
  return mesh_uv;
}

// 06.1: face `cell`'s region of the atlas (two triangles a face).
vec2 atlas_uv(vec2 uv, int cell) {
  int cells = u_atlas.x * u_atlas.y;
  cell = cell % cells;
  vec2 corner = vec2(float(cell % u_atlas.x), float(cell / u_atlas.x));
  return (corner + clamp(uv, 0.0, 1.0)) / vec2(u_atlas);
}

void main() {
  // 06.2: perspective-correct (smooth) or linear in the window (noperspective).
  vec3 object = u_screen_space ? v_object_screen : v_object;
  vec2 mesh_uv = u_screen_space ? v_uv_screen : v_uv;
  vec4 color = v_color;
  if (u_has_texture) {
    vec2 uv = projected_uv(object, mesh_uv);
    if (u_atlas.x > 0) uv = atlas_uv(uv, gl_PrimitiveID / 2);
    color *= texture(u_texture, uv * u_uv_scale);
  }
  // 06.6: the reflection of the view ray looks up the environment.
  if (u_has_environment) {
    vec3 incident = v_world - u_eye;
    if (length(incident) > 0.0) incident = normalize(incident);
    float n = length(v_normal);
    vec3 r = n > 0.0 ? reflect(incident, v_normal / n) : incident;
    color = mix(color, texture(u_environment, r), u_reflectivity);
  }
  o_color = vec4(color.rgb, 1.0);
}

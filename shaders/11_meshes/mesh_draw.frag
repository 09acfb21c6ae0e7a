#version 330 core
// Module 11 — the framework's drawing shader (not a student file), the same formulas as the CPU
// picture's (modules/11_meshes/pipeline.cpp):
//   colour = v_color (0.25 + 0.75 |dot(n, L)|), L = normalize(0.4, 0.8, 0.5), n the unit normal
//            ((0, 0, 1) where it has zero length);
//   then, for each of the triangle's edges that is a mesh edge (kind > 0), the edge's colour mixed
//   in by clamp(1.25 - d, 0, 1), where d, the fragment's distance in pixels to the edge's line, is
//   its barycentric coordinate over that coordinate's window-space gradient.
noperspective in vec3 v_normal;
noperspective in vec3 v_color;
noperspective in vec3 v_barycentric;
flat in ivec3 v_edge_kinds;
uniform int u_wireframe;
layout(location = 0) out vec4 frag_color;

vec3 edge_color(int kind) {
  if (kind == 1) return vec3(0.08, 0.08, 0.1);  // interior
  if (kind == 2) return vec3(0.9, 0.1, 0.1);    // boundary
  if (kind == 3) return vec3(1.0, 0.75, 0.0);   // a spoke of the shown one-ring
  return vec3(1.0, 0.0, 1.0);                   // at a refusal
}

void main() {
  vec3 L = normalize(vec3(0.4, 0.8, 0.5));
  vec3 n = dot(v_normal, v_normal) > 0.0 ? normalize(v_normal) : vec3(0.0, 0.0, 1.0);
  vec3 color = v_color * (0.25 + 0.75 * abs(dot(n, L)));
  // The gradients first, in uniform control flow.
  vec3 dx = dFdx(v_barycentric), dy = dFdy(v_barycentric);
  if (u_wireframe != 0) {
    for (int e = 0; e < 3; ++e) {
      if (v_edge_kinds[e] == 0) continue;
      float length_of_gradient = length(vec2(dx[e], dy[e]));
      if (!(length_of_gradient > 0.0)) continue;
      float d = v_barycentric[e] / length_of_gradient;
      color = mix(color, edge_color(v_edge_kinds[e]), clamp(1.25 - d, 0.0, 1.0));
    }
  }
  frag_color = vec4(color, 1.0);
}

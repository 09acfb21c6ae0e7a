#version 330 core
// Module 10 — the framework's drawing shader (not a student file): two-sided diffuse shading from
// one fixed direction, the same formula as the CPU picture's:
//   colour = a_color (0.25 + 0.75 |dot(n, L)|), L = normalize(0.4, 0.8, 0.5), alpha 1,
// with n the interpolated world normal made unit ((0, 0, 1) where it has zero length).
in vec3 v_normal;
in vec3 v_color;
layout(location = 0) out vec4 frag_color;

void main() {
  vec3 L = normalize(vec3(0.4, 0.8, 0.5));
  vec3 n = dot(v_normal, v_normal) > 0.0 ? v_normal : vec3(0.0, 0.0, 1.0);
  float shade = 0.25 + 0.75 * abs(dot(normalize(n), L));
  frag_color = vec4(v_color * shade, 1.0);
}

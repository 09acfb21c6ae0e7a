#version 330 core
// 11.7 — One Loop step on the GL pipeline (reference solution). The framework's prelude
// loop_given.glsl comes after the #version line: SMOOTH_EVEN .. SHARP_ODD, u_warren,
// stencil_vertex(k) and old_position(v). One point a new vertex (V even ones, then one per edge),
// drawn with the rasterizer off; tf_position is captured by transform feedback.

in vec4 a_stencil;  // x: the rule (SMOOTH_EVEN ...), y: its first vertex, z: how many it reads

out vec3 tf_position;

/// The weight of each of a smooth vertex's n neighbours (Loop's, or Warren's with u_warren).
float beta(int n) {
  if (u_warren == 1) return n == 3 ? 3.0 / 16.0 : 3.0 / (8.0 * float(n));
  float w = 3.0 / 8.0 + cos(6.28318530717958647692 / float(n)) / 4.0;
  return (5.0 / 8.0 - w * w) / float(n);
}

void main() {
  int kind = int(a_stencil.x), first = int(a_stencil.y), count = int(a_stencil.z);
  vec3 p = old_position(stencil_vertex(first));
  if (kind == SMOOTH_EVEN) {
    int n = count - 1;
    vec3 sum = vec3(0.0);
    for (int k = 1; k < count; ++k) sum += old_position(stencil_vertex(first + k));
    float b = beta(n);
    tf_position = (1.0 - float(n) * b) * p + b * sum;
  } else if (kind == CREASE_EVEN) {
    vec3 ends = old_position(stencil_vertex(first + 1)) + old_position(stencil_vertex(first + 2));
    tf_position = 0.75 * p + 0.125 * ends;
  } else if (kind == FIXED_EVEN) {
    tf_position = p;
  } else if (kind == SMOOTH_ODD) {
    vec3 b = old_position(stencil_vertex(first + 1));
    vec3 c = old_position(stencil_vertex(first + 2)), d = old_position(stencil_vertex(first + 3));
    tf_position = 0.375 * (p + b) + 0.125 * (c + d);
  } else {
    tf_position = 0.5 * (p + old_position(stencil_vertex(first + 1)));
  }
}

#version 330 core
// 11.7 — One Loop step on the GL pipeline (student file); see framework/modules/11_meshes/loop_gl.h
// and the rules of 11.5 in framework/contracts/meshes.h. The framework's prelude loop_given.glsl
// comes after the #version line: SMOOTH_EVEN .. SHARP_ODD, u_warren, stencil_vertex(k) and
// old_position(v). One point a new vertex (V even ones, then one per edge), drawn with the
// rasterizer off; tf_position is captured by transform feedback. The same rules as your C++, in float.

in vec4 a_stencil;  // x: the rule (SMOOTH_EVEN ...), y: its first vertex, z: how many it reads

out vec3 tf_position;

void main() {
  int kind = int(a_stencil.x), first = int(a_stencil.y), count = int(a_stencil.z);
  // TODO(11.7): SMOOTH_EVEN reads v then its n = count - 1 neighbours: (1 - n beta) v + beta (their
  //   sum), with Loop's beta, or Warren's when u_warren == 1.
  // TODO(11.7): CREASE_EVEN reads v, s_1, s_2: 3/4 v + 1/8 (s_1 + s_2); FIXED_EVEN reads v: v.
  // TODO(11.7): SMOOTH_ODD reads a, b, c, d: 3/8 (a + b) + 1/8 (c + d); SHARP_ODD reads a, b: the
  //   midpoint.
  tf_position = vec3(0.0);  // for now: every new vertex at the origin
}

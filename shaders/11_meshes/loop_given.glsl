// Module 11's prelude to the student's loop_step.vert (11.7), put after its #version line: the
// stencil kinds, the uniforms, and the two reads every rule needs.

// A new vertex's rule (a_stencil.x), as loop_gl.h's StencilKind.
const int SMOOTH_EVEN = 0;  // reads v, then its n neighbours
const int CREASE_EVEN = 1;  // reads v, s_1, s_2 (the other ends of its two sharp edges)
const int FIXED_EVEN = 2;   // reads v (a corner, or an isolated vertex)
const int SMOOTH_ODD = 3;   // reads a, b, c, d
const int SHARP_ODD = 4;    // reads a, b

uniform samplerBuffer u_positions;         // the old positions, xyz
uniform samplerBuffer u_stencil_vertices;  // every stencil's vertices, one a texel (x)
uniform int u_warren;                      // 1: Warren's beta, 0: Loop's

/// The k-th vertex a stencil reads (k from its first, a_stencil.y).
int stencil_vertex(int k) {
  return int(texelFetch(u_stencil_vertices, k).x);
}

/// Old vertex v's position.
vec3 old_position(int v) {
  return texelFetch(u_positions, v).xyz;
}

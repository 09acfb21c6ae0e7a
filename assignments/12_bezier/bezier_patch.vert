#version 330 core
// 12.5 — Bicubic patches evaluated on the GL pipeline. The framework's prelude patch_given.glsl
// comes after the #version line: control_point(slot, i, j) and u_clip_from_world. One vertex a
// (u, v) of a grid (a_vertex.xy), its patch in a_vertex.z; the same rules as the CPU's patch_frame
// (framework/contracts/bezier.h, 12.3), in float.

layout(location = 0) in vec3 a_vertex;  // u, v, and the patch (its slot in u_patches)

out vec3 tf_position;  // S(u, v), world space (captured by transform feedback, or shaded)
out vec3 tf_normal;    // the unit normal, or (0, 0, 0)
out vec2 tf_uv;        // (u, v)

void main() {
  int slot = int(a_vertex.z);
  // TODO(12.5): de Casteljau on each column at u (Q_j) and on their derivatives (D_j), then at v:
  // the position, du and dv; the normal normalize(du x dv), with the contract's fallback where it is
  // degenerate (the mixed partial: the hodograph of D at v).
  tf_position = control_point(slot, 0, 0);
  tf_normal = vec3(0.0);
  tf_uv = a_vertex.xy;
  gl_Position = u_clip_from_world * vec4(tf_position, 1.0);
}

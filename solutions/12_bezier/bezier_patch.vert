#version 330 core
// 12.5 — Bicubic patches evaluated on the GL pipeline (reference solution). The framework's prelude
// patch_given.glsl comes after the #version line: control_point(slot, i, j) and u_clip_from_world.
// One vertex a (u, v) of a grid (a_vertex.xy), its patch in a_vertex.z; the same rules as
// the CPU's patch_frame (framework/contracts/bezier.h, 12.3), in float.

layout(location = 0) in vec3 a_vertex;  // u, v, and the patch (its slot in u_patches)

out vec3 tf_position;  // S(u, v), world space (captured by transform feedback, or shaded)
out vec3 tf_normal;    // the unit normal, or (0, 0, 0)
out vec2 tf_uv;        // (u, v)

/// The cubic p0 .. p3 at t by de Casteljau.
vec3 cubic_point(vec3 p0, vec3 p1, vec3 p2, vec3 p3, float t) {
  float s = 1.0 - t;
  vec3 a = s * p0 + t * p1, b = s * p1 + t * p2, c = s * p2 + t * p3;
  vec3 d = s * a + t * b, e = s * b + t * c;
  return s * d + t * e;
}

/// Its derivative at t: the hodograph 3 (p1 - p0), 3 (p2 - p1), 3 (p3 - p2) by de Casteljau.
vec3 cubic_derivative(vec3 p0, vec3 p1, vec3 p2, vec3 p3, float t) {
  float s = 1.0 - t;
  vec3 a = 3.0 * (p1 - p0), b = 3.0 * (p2 - p1), c = 3.0 * (p3 - p2);
  vec3 d = s * a + t * b, e = s * b + t * c;
  return s * d + t * e;
}

/// The quadratic q0 .. q2 at t by de Casteljau (the mixed partial's hodograph).
vec3 quadratic_point(vec3 q0, vec3 q1, vec3 q2, float t) {
  float s = 1.0 - t;
  return s * (s * q0 + t * q1) + t * (s * q1 + t * q2);
}

void main() {
  int slot = int(a_vertex.z);
  float u = a_vertex.x, v = a_vertex.y;
  vec3 q[4], d[4];
  for (int j = 0; j < 4; ++j) {
    vec3 p0 = control_point(slot, 0, j), p1 = control_point(slot, 1, j);
    vec3 p2 = control_point(slot, 2, j), p3 = control_point(slot, 3, j);
    q[j] = cubic_point(p0, p1, p2, p3, u);
    d[j] = cubic_derivative(p0, p1, p2, p3, u);
  }
  vec3 position = cubic_point(q[0], q[1], q[2], q[3], v);
  vec3 du = cubic_point(d[0], d[1], d[2], d[3], v);
  vec3 dv = cubic_derivative(q[0], q[1], q[2], q[3], v);
  vec3 n = cross(du, dv);
  if (length(n) <= 1e-10 * (dot(du, du) + dot(dv, dv))) {
    // Degenerate here: the mixed partial, the hodograph of D_0 .. D_3 at v.
    vec3 duv = quadratic_point(3.0 * (d[1] - d[0]), 3.0 * (d[2] - d[1]), 3.0 * (d[3] - d[2]), v);
    if (length(dv) <= length(du))
      n = (u > 0.5 ? -1.0 : 1.0) * cross(du, duv);
    else
      n = (v > 0.5 ? -1.0 : 1.0) * cross(duv, dv);
  }
  tf_position = position;
  tf_normal = dot(n, n) > 1e-30 ? normalize(n) : vec3(0.0);
  tf_uv = a_vertex.xy;
  gl_Position = u_clip_from_world * vec4(position, 1.0);
}

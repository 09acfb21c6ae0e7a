#version 330 core
// Module 09 — the GL version's fragment shader (student file); see framework/contracts/ray_tracing.h
// ("The GL version", 09.7). The framework's prelude ray_tracing_given.glsl comes before this file,
// after the #version line and the defines (MAX_SPHERES, MAX_PLANES, MAX_LIGHTS, STACK_SIZE,
// CHECKED_READS, NODES_VIEW): the uniforms, the checked reads (node_lo, triangle_corner,
// material_kd, ...), SurfaceHit, light_sample, safe_normalize and kInfinity.
// Yours is trace_pixel (09.7): the camera ray through the pixel centre as camera_ray does, its
// nearest hit through the flattened BVH with a fixed-size stack as bvh_closest_hit does (then the
// spheres and the planes), shaded as trace() does, with shadow rays as secondary_ray and
// bvh_any_hit make them and the mirror bounces as a loop (GLSL has no recursion). The same
// formulas as your C++ in float, so the CPU and GL pictures agree to an 8-bit step or two.

layout(location = 0) out vec4 frag_color;

// Put your types and helper functions here (a Ray struct, camera_ray, intersect_plane,
// intersect_sphere, intersect_triangle, intersect_triangle_watertight, intersect_box, the BVH's
// closest and any hit, secondary_ray, the mirror loop, ...). GLSL has no recursion; every loop must
// end (bound it), and a stack must never be written past STACK_SIZE.

// 09.7 The colour seen through window position `window_position` (gl_FragCoord.xy).
vec3 trace_pixel(vec2 window_position) {
  // TODO(09.7): the camera ray through window_position, as camera_ray (09.1) computes it from
  //   u_eye, u_forward, u_right, u_up, u_orthographic, u_tan_half_fov_y, u_half_height, u_near and u_size.
  // TODO(09.7): its nearest hit: the triangles through the BVH in u_nodes from node 0 as
  //   bvh_closest_hit does (node_lo / node_hi / node_first / node_count; count > 0: a leaf of triangles
  //   first .. first + count - 1, read with triangle_corner; the slab test as intersect_box; near child
  //   first, a fixed int stack of STACK_SIZE; ties in t to the smaller index), the test u_watertight
  //   picks; then the spheres and the planes (a tie goes to the triangle).
  // TODO(09.7): shade it as trace() (09.6): no hit: u_background; else each light's light_sample
  //   where the shadow ray (secondary_ray by u_guard and u_epsilon, an any-hit traversal) is not
  //   blocked (ambient light never is), and up to u_max_depth mirror bounces as a loop; every channel
  //   clamped to [0, 1] at each level as trace() clamps it.
  return clamp(u_background, 0.0, 1.0);  // for now: every ray misses
}

// ---- Given: the framework's main (do not change). framework_color (the prelude) shows the boxes
// tested with NODES_VIEW 1, and magenta after a read outside a buffer with CHECKED_READS 1.
void main() {
  frag_color = framework_color(trace_pixel(gl_FragCoord.xy));
}

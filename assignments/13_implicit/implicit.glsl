// 13.5 — The GL version: the distance functions, the tree and the march in GLSL (float), as the
// C++ ones. Functions only (no main, no in, no out): the framework's shaders include this file after
// implicit_given.glsl and module 05's lighting.glsl; see framework/contracts/implicit.h for the
// uniforms, the defines and what is given.

float sphere_distance(vec3 p, float radius) {
  // TODO(13.5): as the C++ one.
  return 0.0;
}

float box_distance(vec3 p, vec3 half_size) {
  // TODO(13.5): as the C++ one.
  return 0.0;
}

float torus_distance(vec3 p, float major, float minor) {
  // TODO(13.5): as the C++ one.
  return 0.0;
}

float plane_distance(vec3 p, vec3 normal, float offset) {
  // TODO(13.5): as the C++ one.
  return 0.0;
}

float capsule_distance(vec3 p, vec3 a, vec3 b, float radius) {
  // TODO(13.5): as the C++ one.
  return 0.0;
}

float primitive_distance(int i, vec3 p) {
  // TODO(13.5): primitive i of the uniforms (u_shape[i], u_center[i], ...), as the C++ one.
  return 0.0;
}

float csg_union(float a, float b) {
  // TODO(13.5): as the C++ one.
  return 0.0;
}

float csg_intersection(float a, float b) {
  // TODO(13.5): as the C++ one.
  return 0.0;
}

float csg_difference(float a, float b) {
  // TODO(13.5): as the C++ one.
  return 0.0;
}

float smooth_union(float a, float b, float k) {
  // TODO(13.5): as the C++ one.
  return 0.0;
}

float tree_distance(vec3 p) {
  // TODO(13.5): run the postfix program u_program[0 .. u_program_length) on a stack of
  // STACK_SIZE floats; 1e30 for an empty program.
  return 0.0;
}

vec4 sphere_trace(vec3 origin, vec3 direction, float t_min, float t_max) {
  // TODO(13.5): as the C++ one, every evaluation through scene_distance(); (t, steps, status, 0).
  return vec4(0.0, 0.0, float(STATUS_MISS), 0.0);
}

vec3 scene_gradient(vec3 p, float h) {
  // TODO(13.5): central differences through scene_distance().
  return vec3(0.0);
}

float soft_shadow(vec3 point, vec3 to_light, float t_max) {
  // TODO(13.5): as the C++ one, with u_shadow_k, u_shadow_t_min and u_shadow_steps.
  return 1.0;
}

// 13.5 — The GL version: the distance functions, the tree and the march in GLSL (float), as the
// C++ ones. Functions only (no main, no in, no out): the framework's shaders include this file after
// implicit_given.glsl and module 05's lighting.glsl; see framework/contracts/implicit.h for the
// uniforms, the defines and what is given.

float sphere_distance(vec3 p, float radius) {
  return length(p) - radius;
}

float box_distance(vec3 p, vec3 half_size) {
  vec3 q = abs(p) - half_size;
  return length(max(q, vec3(0.0))) + min(max(q.x, max(q.y, q.z)), 0.0);
}

float torus_distance(vec3 p, float major, float minor) {
  vec2 r = vec2(length(p.xz) - major, p.y);
  return length(r) - minor;
}

float plane_distance(vec3 p, vec3 normal, float offset) {
  return dot(p, normal) - offset;
}

float capsule_distance(vec3 p, vec3 a, vec3 b, float radius) {
  vec3 ab = b - a;
  float length2 = dot(ab, ab);
  float h = length2 > 0.0 ? clamp(dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return length(p - a - h * ab) - radius;
}

float primitive_distance(int i, vec3 p) {
  vec3 q = p - u_center[i];
  if (u_twist[i] != 0.0) q = twisted(q, u_twist[i]);
  int shape = u_shape[i];
  float d;
  if (shape == SHAPE_SPHERE) d = sphere_distance(q, u_radius[i]);
  else if (shape == SHAPE_BOX) d = box_distance(q, u_size[i]);
  else if (shape == SHAPE_TORUS) d = torus_distance(q, u_radius[i], u_minor[i]);
  else if (shape == SHAPE_PLANE) d = plane_distance(q, u_size[i], u_radius[i]);
  else d = capsule_distance(q, u_size[i], u_end[i], u_radius[i]);
  if (u_displace[i] != 0.0) d += displacement(q, u_displace[i], u_frequency[i]);
  return d;
}

float csg_union(float a, float b) {
  return min(a, b);
}

float csg_intersection(float a, float b) {
  return max(a, b);
}

float csg_difference(float a, float b) {
  return max(a, -b);
}

float smooth_union(float a, float b, float k) {
  if (!(k > 0.0)) return min(a, b);
  float h = clamp(0.5 + (b - a) / (2.0 * k), 0.0, 1.0);
  return (1.0 - h) * b + h * a - k * h * (1.0 - h);
}

float tree_distance(vec3 p) {
  float stack[STACK_SIZE];
  int top = 0;
  for (int k = 0; k < u_program_length; ++k) {
    int code = u_program[k];
    int op = code % 8;
    if (op == OP_PRIMITIVE) {
      stack[top] = primitive_distance(code / 8, p);
      ++top;
      continue;
    }
    float b = stack[top - 1];
    float a = stack[top - 2];
    top -= 2;
    float r;
    if (op == OP_UNION) r = csg_union(a, b);
    else if (op == OP_INTERSECTION) r = csg_intersection(a, b);
    else if (op == OP_DIFFERENCE) r = csg_difference(a, b);
    else r = smooth_union(a, b, u_smoothness[k]);
    stack[top] = r;
    ++top;
  }
  return top > 0 ? stack[0] : 1e30;
}

vec4 sphere_trace(vec3 origin, vec3 direction, float t_min, float t_max) {
  float t = t_min;
  for (int step = 0; step < u_max_steps; ++step) {
    float d = scene_distance(origin + t * direction);
    if (step == 0 && d < 0.0) return vec4(t_min, float(step + 1), float(STATUS_INSIDE), 0.0);
    if (d < u_tolerance) return vec4(t, float(step + 1), float(STATUS_HIT), 0.0);
    t += u_safety * d;
    if (t > t_max) return vec4(t, float(step + 1), float(STATUS_MISS), 0.0);
  }
  return vec4(t, float(u_max_steps), float(STATUS_STEP_LIMIT), 0.0);
}

vec3 scene_gradient(vec3 p, float h) {
  vec3 g;
  for (int k = 0; k < 3; ++k) {
    vec3 step = vec3(0.0);
    step[k] = h;
    float plus = scene_distance(p + step);
    float minus = scene_distance(p - step);
    g[k] = (plus - minus) / (2.0 * h);
  }
  return g;
}

float soft_shadow(vec3 point, vec3 to_light, float t_max) {
  float res = 1.0;
  float t = u_shadow_t_min;
  for (int step = 0; step < u_shadow_steps; ++step) {
    float h = scene_distance(point + t * to_light);
    if (h < 1e-6) return 0.0;
    res = min(res, u_shadow_k * h / t);
    t += h;
    if (t >= t_max) break;
  }
  return clamp(res, 0.0, 1.0);
}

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

// ---- Rays and hits (09.1, 09.2)

// origin + t direction, t in (t_min, t_max).
struct Ray {
  vec3 origin;
  vec3 direction;
  float t_min;
  float t_max;
};

// A hit on one primitive: triangles 0 .. u_triangle_count - 1 (their place in BVH order), then the
// spheres, then the planes. primitive -1: none.
struct Hit {
  float t;
  float b1, b2;  // triangles: the barycentric weights of corners b and c
  int primitive;
};

const int kMaxBounces = 16;  // the max_depth parameter's largest value (the mirror chain's arrays)
// The slab test's far distance grows by 2 gamma(3) = 6 FLT_EPSILON (1 + 3 / 2^22, exact in float).
const float kRoundUp = 1.0000007152557373;

bool finite(float x) {
  return !isnan(x) && !isinf(x);
}

// v / |v| as glm::normalize computes it (v times 1 / sqrt(v.v)).
vec3 unit(vec3 v) {
  return v * (1.0 / sqrt(dot(v, v)));
}

// Whether t lies in the ray's open interval (false for NaN).
bool in_range(Ray ray, float t) {
  return t > ray.t_min && t < ray.t_max;
}

// A ray that can hit something: a nonzero finite direction and a finite origin.
bool valid_ray(Ray ray) {
  float d2 = dot(ray.direction, ray.direction);
  return d2 > 0.0 && finite(d2) && finite(ray.origin.x) && finite(ray.origin.y) && finite(ray.origin.z);
}

// 09.1 The camera ray through window position p (a pixel centre: gl_FragCoord.xy).
Ray camera_ray(vec2 p) {
  float s = 2.0 * p.x / u_size.x - 1.0;  // -1 at the left edge, +1 at the right
  float r = 2.0 * p.y / u_size.y - 1.0;  // -1 at the bottom, +1 at the top
  float aspect = u_size.x / u_size.y;
  Ray ray;
  ray.t_max = kInfinity;
  if (u_orthographic) {
    ray.origin = u_eye + s * aspect * u_half_height * u_right + r * u_half_height * u_up;
    ray.direction = u_forward;
    ray.t_min = u_near;
    return ray;
  }
  float h = u_tan_half_fov_y;
  ray.origin = u_eye;
  ray.direction = unit(u_forward + s * aspect * h * u_right + r * h * u_up);
  ray.t_min = u_near / dot(ray.direction, u_forward);  // the near plane, not a sphere
  return ray;
}

// 09.2 The plane through `point` with normal `normal`: t in (t_min, t_max), or kInfinity.
float intersect_plane(Ray ray, vec3 point, vec3 normal) {
  float d_dot_n = dot(ray.direction, normal);
  float limit = 1e-12 * sqrt(dot(ray.direction, ray.direction)) * sqrt(dot(normal, normal));
  if (isnan(d_dot_n) || !(abs(d_dot_n) > limit)) return kInfinity;  // parallel (or NaN)
  float t = dot(point - ray.origin, normal) / d_dot_n;
  return in_range(ray, t) ? t : kInfinity;
}

// 09.2 The sphere: the smallest root in (t_min, t_max) of the stable quadratic, or kInfinity.
float intersect_sphere(Ray ray, vec3 center, float radius) {
  vec3 d = ray.direction;
  vec3 oc = ray.origin - center;
  float a = dot(d, d);
  if (isnan(a) || isnan(radius) || !(a > 0.0) || !(radius > 0.0)) return kInfinity;
  float b = dot(d, oc);
  float c = dot(oc, oc) - radius * radius;
  vec3 l = oc - (b / a) * d;  // from the centre to the point of the line nearest it
  float discriminant = a * (radius * radius - dot(l, l));
  if (isnan(discriminant) || !(discriminant >= 0.0)) return kInfinity;
  float root = sqrt(discriminant);
  float q = -(b + ((floatBitsToUint(b) & 0x80000000u) != 0u ? -root : root));  // copysign(root, b)
  float t0 = q / a, t1 = q != 0.0 ? c / q : t0;
  if (t0 > t1) {
    float swap = t0;
    t0 = t1;
    t1 = swap;
  }
  if (in_range(ray, t0)) return t0;
  return in_range(ray, t1) ? t1 : kInfinity;
}

// 09.2 Moller-Trumbore: whether the ray hits triangle (a, b, c), either face; t and b1, b2 if so.
bool intersect_triangle(Ray ray, vec3 a, vec3 b, vec3 c, out float t, out float b1, out float b2) {
  t = kInfinity;
  b1 = 0.0;
  b2 = 0.0;
  vec3 e1 = b - a, e2 = c - a;
  vec3 p = cross(ray.direction, e2);
  float det = dot(e1, p);
  if (isnan(det) || !(abs(det) > 1e-12)) return false;  // parallel, degenerate or NaN
  float inverse = 1.0 / det;
  vec3 s = ray.origin - a;
  b1 = dot(s, p) * inverse;
  if (!(b1 >= 0.0 && b1 <= 1.0)) return false;
  vec3 q = cross(s, e1);
  b2 = dot(ray.direction, q) * inverse;
  if (!(b2 >= 0.0 && b1 + b2 <= 1.0)) return false;
  t = dot(e2, q) * inverse;
  return in_range(ray, t);
}

// The 2D edge function x1 y2 - y1 x2 of two sheared corners. The C++ recomputes it in double when
// it rounds to 0; GLSL 3.30 has no double, so an exact 0 stays 0 (zero counts as either sign, so a
// ray through a shared edge still hits at least one side; it may hit both). The two corners are
// taken in one fixed order, so a shared edge's function in the neighbouring triangle is exactly the
// negation even where the compiler fuses the multiply and the subtract (no leak from rounding).
float edge_function(float x1, float y1, float x2, float y2) {
  if (x2 < x1 || (x2 == x1 && y2 < y1)) return -(x2 * y1 - y2 * x1);
  return x1 * y2 - y1 * x2;
}

// 09.2 The watertight test (Woop, Benthin and Wald): as intersect_triangle.
bool intersect_triangle_watertight(Ray ray, vec3 a, vec3 b, vec3 c, out float t, out float b1, out float b2) {
  t = kInfinity;
  b1 = 0.0;
  b2 = 0.0;
  vec3 d = ray.direction;
  float d2 = dot(d, d);
  if (isnan(d2) || !(d2 > 0.0)) return false;  // zero or NaN direction
  vec3 m = abs(d);
  int kz = m.x >= m.y && m.x >= m.z ? 0 : (m.y >= m.z ? 1 : 2);  // ties to the lower axis
  int kx = kz == 2 ? 0 : kz + 1;
  int ky = kx == 2 ? 0 : kx + 1;
  if (d[kz] < 0.0) {  // keep the winding
    int swap = kx;
    kx = ky;
    ky = swap;
  }
  float sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = 1.0 / d[kz];
  vec3 A = a - ray.origin, B = b - ray.origin, C = c - ray.origin;
  // Shear and scale so the ray runs along +z through the origin of the (x, y) plane.
  float ax = A[kx] - sx * A[kz], ay = A[ky] - sy * A[kz];
  float bx = B[kx] - sx * B[kz], by = B[ky] - sy * B[kz];
  float cx = C[kx] - sx * C[kz], cy = C[ky] - sy * C[kz];
  float u = edge_function(cx, cy, bx, by);  // the weight of a
  float v = edge_function(ax, ay, cx, cy);  // of b
  float w = edge_function(bx, by, ax, ay);  // of c
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
  float det = u + v + w;
  if (!finite(det) || det == 0.0) return false;
  t = (u * sz * A[kz] + v * sz * B[kz] + w * sz * C[kz]) / det;
  if (!in_range(ray, t)) return false;
  b1 = v / det;
  b2 = w / det;
  return true;
}

// The triangle test u_watertight picks, on triangle k (its place in BVH order).
bool triangle_test(Ray ray, int k, out float t, out float b1, out float b2) {
  vec3 a = triangle_corner(k, 0), b = triangle_corner(k, 1), c = triangle_corner(k, 2);
  if (u_watertight) return intersect_triangle_watertight(ray, a, b, c, t, b1, b2);
  return intersect_triangle(ray, a, b, c, t, b1, b2);
}

// ---- The BVH (09.4)

// How far past the nearest hit a box may be entered and still hold it (contracts/ray_tracing.h
// kTieRoom): the slab test's rounding must not lose a tie at a shared edge.
const float kTieRoom = 1e-6;
float reach(float best_t) {
  return best_t + kTieRoom * abs(best_t);
}

// The slab test on node `node`'s box (one box tested): whether the ray meets it for some t in
// (t_min, t_max); the entry t (clamped to t_min) if so. A zero direction component: inside the slab
// or never (no 0 * infinity).
bool intersect_box(Ray ray, vec3 inverse, int node, float t_max, out float t_entry) {
  vec3 lo = node_lo(node), hi = node_hi(node);
  float t0 = ray.t_min, t1 = t_max;
  t_entry = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    float o = ray.origin[axis];
    if (ray.direction[axis] == 0.0) {  // parallel to the slab: inside it or never
      if (!(o >= lo[axis] && o <= hi[axis])) return false;
      continue;
    }
    float t_near = (lo[axis] - o) * inverse[axis];
    float t_far = (hi[axis] - o) * inverse[axis];
    if (t_near > t_far) {
      float swap = t_near;
      t_near = t_far;
      t_far = swap;
    }
    t_far *= kRoundUp;
    t0 = t_near > t0 ? t_near : t0;
    t1 = t_far < t1 ? t_far : t1;
    if (!(t0 <= t1)) return false;
  }
  t_entry = t0;
  return true;
}

// The nearest triangle hit through the BVH: near child first, pruned by the nearest t so far, ties
// to the smaller index. Each node is pushed at most once, so u_node_count pops always suffice (the
// bound only stops a broken tree); the stack never grows past STACK_SIZE.
Hit bvh_closest_hit(Ray ray) {
  Hit best = Hit(kInfinity, 0.0, 0.0, -1);
  if (u_node_count <= 0 || !valid_ray(ray)) return best;
  vec3 inverse = 1.0 / ray.direction;
  int stack_node[STACK_SIZE];
  float stack_entry[STACK_SIZE];
  int top = 0;
  float entry;
  if (intersect_box(ray, inverse, 0, ray.t_max, entry)) {
    stack_node[0] = 0;
    stack_entry[0] = entry;
    top = 1;
  }
  for (int pops = 0; pops < u_node_count && top > 0; ++pops) {
    --top;
    int node = stack_node[top];
    if (stack_entry[top] > reach(best.t)) continue;  // entered beyond the nearest hit so far
    int count = node_count(node);
    int first = node_first(node);
    if (count > 0) {  // a leaf: triangles first .. first + count - 1
      for (int j = 0; j < count && j < u_triangle_count; ++j) {
        int k = first + j;
        float t, b1, b2;
        if (triangle_test(ray, k, t, b1, b2) && (t < best.t || (t == best.t && k < best.primitive)))
          best = Hit(t, b1, b2, k);
      }
      continue;
    }
    int child0 = node + 1, child1 = first;
    float entry0, entry1;
    bool hit0 = intersect_box(ray, inverse, child0, reach(best.t), entry0);
    bool hit1 = intersect_box(ray, inverse, child1, reach(best.t), entry1);
    if (!hit0 && !hit1) continue;
    bool first_near = hit0 && hit1 ? !(entry1 < entry0) : hit0;
    if (hit0 && hit1 && top < STACK_SIZE) {  // the far child waits
      stack_node[top] = first_near ? child1 : child0;
      stack_entry[top] = first_near ? entry1 : entry0;
      ++top;
    }
    if (top < STACK_SIZE) {  // the near child is popped next
      stack_node[top] = first_near ? child0 : child1;
      stack_entry[top] = first_near ? entry0 : entry1;
      ++top;
    }
  }
  return best;
}

// Whether any triangle is hit with t in (t_min, t_max): stops at the first.
bool bvh_any_hit(Ray ray) {
  if (u_node_count <= 0 || !valid_ray(ray)) return false;
  vec3 inverse = 1.0 / ray.direction;
  int stack_node[STACK_SIZE];
  int top = 0;
  bool found = false;
  float entry;
  if (intersect_box(ray, inverse, 0, ray.t_max, entry)) {
    stack_node[0] = 0;
    top = 1;
  }
  for (int pops = 0; pops < u_node_count && top > 0 && !found; ++pops) {
    --top;
    int node = stack_node[top];
    int count = node_count(node);
    int first = node_first(node);
    if (count > 0) {
      for (int j = 0; j < count && j < u_triangle_count && !found; ++j) {
        float t, b1, b2;
        found = triangle_test(ray, first + j, t, b1, b2);
      }
      continue;
    }
    // The second child first, so the first child (node + 1) is popped next.
    if (intersect_box(ray, inverse, first, ray.t_max, entry) && top < STACK_SIZE) stack_node[top++] = first;
    if (intersect_box(ray, inverse, node + 1, ray.t_max, entry) && top < STACK_SIZE) stack_node[top++] = node + 1;
  }
  return found;
}

// ---- The scene: triangles, then spheres, then planes (ties go to the earlier kind)

int sphere_count() {
  return clamp(u_sphere_count, 0, MAX_SPHERES);
}

int plane_count() {
  return clamp(u_plane_count, 0, MAX_PLANES);
}

// The nearest hit over every primitive.
Hit nearest(Ray ray) {
  Hit best = bvh_closest_hit(ray);
  int spheres = sphere_count(), planes = plane_count();
  for (int i = 0; i < spheres; ++i) {
    float t = intersect_sphere(ray, u_spheres[i].xyz, u_spheres[i].w);
    if (t < best.t) best = Hit(t, 0.0, 0.0, u_triangle_count + i);
  }
  for (int i = 0; i < planes; ++i) {
    float t = intersect_plane(ray, u_plane_point[i], u_plane_normal[i]);
    if (t < best.t) best = Hit(t, 0.0, 0.0, u_triangle_count + spheres + i);
  }
  return best;
}

// Whether anything is hit with t in (t_min, t_max) (shadow rays).
bool occluded(Ray ray) {
  if (bvh_any_hit(ray)) return true;
  for (int i = 0; i < sphere_count(); ++i)
    if (intersect_sphere(ray, u_spheres[i].xyz, u_spheres[i].w) < kInfinity) return true;
  for (int i = 0; i < plane_count(); ++i)
    if (intersect_plane(ray, u_plane_point[i], u_plane_normal[i]) < kInfinity) return true;
  return false;
}

// The surface of a hit: the point from the barycentrics and the interpolated normal for a
// triangle, origin + t direction for spheres and planes; the material.
SurfaceHit surface(Hit hit, Ray ray) {
  SurfaceHit s = SurfaceHit(false, kInfinity, vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), 32.0, 0.0);
  if (hit.primitive < 0) return s;
  s.found = true;
  s.t = hit.t;
  int spheres = sphere_count();
  int material = 0;
  if (hit.primitive < u_triangle_count) {
    int k = hit.primitive;
    float b0 = 1.0 - hit.b1 - hit.b2;
    s.point = b0 * triangle_corner(k, 0) + hit.b1 * triangle_corner(k, 1) + hit.b2 * triangle_corner(k, 2);
    vec3 n0 = triangle_normal(k, 0);
    vec3 normal = b0 * n0 + hit.b1 * triangle_normal(k, 1) + hit.b2 * triangle_normal(k, 2);
    s.normal = dot(normal, normal) > 0.0 ? unit(normal) : n0;
    material = triangle_material(k);
  } else if (hit.primitive < u_triangle_count + spheres) {
    int i = hit.primitive - u_triangle_count;
    s.point = ray.origin + hit.t * ray.direction;
    s.normal = unit(s.point - u_spheres[i].xyz);
    material = u_sphere_material[i];
  } else {
    int i = hit.primitive - u_triangle_count - spheres;
    s.point = ray.origin + hit.t * ray.direction;
    s.normal = u_plane_normal[i];
    material = u_plane_material[i];
  }
  s.kd = material_kd(material);
  s.ks = material_ks(material);
  s.shininess = material_shininess(material);
  s.reflectivity = material_reflectivity(material);
  return s;
}

// ---- Whitted shading (09.6)

// Every channel clamped to [0, 1]; NaN gives 0.
vec3 output_color(vec3 c) {
  return vec3(c.r > 0.0 ? min(c.r, 1.0) : 0.0, c.g > 0.0 ? min(c.g, 1.0) : 0.0, c.b > 0.0 ? min(c.b, 1.0) : 0.0);
}

// The mirror direction of unit d about unit n.
vec3 mirror(vec3 d, vec3 n) {
  return d - 2.0 * dot(d, n) * n;
}

// The ray from surface s towards `direction`, guarded as u_guard says (secondary_ray).
Ray secondary_ray(SurfaceHit s, vec3 direction, float t_max) {
  Ray ray = Ray(s.point, direction, 0.0, t_max);
  if (u_guard == 0) {  // Offset: off the surface on the new ray's side, stopping short by as much
    vec3 n = dot(s.normal, direction) >= 0.0 ? s.normal : -s.normal;
    ray.origin = s.point + u_epsilon * n;
    ray.t_max = t_max - u_epsilon;
  } else if (u_guard == 1) {  // TMin
    ray.t_min = u_epsilon;
  }
  return ray;
}

// trace() without recursion. Going down the mirror chain, level i keeps its unclamped local part
// and its mirror share k; the deepest level's colour (the background, or its clamped local part)
// then goes back up as trace()'s returns do: colour = output_color((1 - k) local + k colour).
vec3 trace(Ray camera) {
  vec3 local_part[kMaxBounces + 1];
  float share[kMaxBounces + 1];
  int max_depth = clamp(u_max_depth, 0, kMaxBounces);
  Ray ray = camera;
  vec3 color = vec3(0.0);
  int depth = 0;
  for (; depth <= kMaxBounces; ++depth) {
    SurfaceHit s = surface(nearest(ray), ray);
    if (!s.found) {
      color = output_color(u_background);
      break;
    }
    vec3 to_eye = -unit(ray.direction);
    vec3 local = vec3(0.0);
    for (int i = 0; i < MAX_LIGHTS; ++i) {
      if (i >= u_light_count) break;
      vec3 to_light;
      float distance;
      vec3 c = light_sample(i, s, to_eye, to_light, distance);
      bool ambient = to_light == vec3(0.0);  // ambient light is never shadowed
      if (ambient || !occluded(secondary_ray(s, to_light, distance))) local += c;
    }
    if (!(s.reflectivity > 0.0) || depth >= max_depth) {
      color = output_color(local);
      break;
    }
    local_part[depth] = local;
    share[depth] = min(s.reflectivity, 1.0);
    ray = secondary_ray(s, mirror(-to_eye, s.normal), kInfinity);
  }
  for (int level = min(depth, kMaxBounces) - 1; level >= 0; --level)
    color = output_color((1.0 - share[level]) * local_part[level] + share[level] * color);
  return color;
}

// 09.7 The colour seen through window position `window_position` (gl_FragCoord.xy).
vec3 trace_pixel(vec2 window_position) {
  return trace(camera_ray(window_position));
}

// ---- Given: the framework's main (do not change). framework_color (the prelude) shows the boxes
// tested with NODES_VIEW 1, and magenta after a read outside a buffer with CHECKED_READS 1.
void main() {
  frag_color = framework_color(trace_pixel(gl_FragCoord.xy));
}

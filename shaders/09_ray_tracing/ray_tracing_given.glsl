// Module 09 — the framework's prelude of the GL version (not a student file): the framework puts it
// after the #version line and the defines (MAX_SPHERES, MAX_PLANES, MAX_LIGHTS, STACK_SIZE,
// CHECKED_READS, NODES_VIEW) and before your ray_tracing.frag. Layout, uniforms and rules as in
// framework/contracts/ray_tracing.h ("The GL version"). It goes into the vertex stage too (a
// program's preludes go into both stages), so it holds nothing that only a fragment shader may
// have (no gl_FragCoord, no output, no main): your ray_tracing.frag declares frag_color and ends with
// the framework's main(), frag_color = framework_color(trace_pixel(gl_FragCoord.xy)).
//
// What it gives you:
//   the uniforms below; SurfaceHit; light_sample (as the C++ one); the checked reads node_lo(i),
//   node_hi(i), node_first(i), node_count(i), triangle_corner(i, k), triangle_material(i),
//   triangle_normal(i, k), material_kd(m), material_ks(m), material_shininess(m),
//   material_reflectivity(m); safe_normalize; kInfinity; the prototype of your trace_pixel.
// Its other names are taken too (read_in_bounds, node_texel, triangle_texel, material_texel,
// cap_radiance, spot_factor, specular_power, framework_color, kMinDistanceSquared, kMaxRadiance).
// With CHECKED_READS 1 a read outside its buffer returns zeros and sets g_read_out_of_bounds (the
// pixel turns magenta); every node_lo call counts one box tested in g_nodes_visited (NODES_VIEW 1
// shows that count instead of the colour).

const float kInfinity = 1.0 / 0.0;  // +infinity (IEEE): a ray's t_max, "no hit"
const float kMinDistanceSquared = 1e-4;  // as module 05 (contracts/shading.h)
const float kMaxRadiance = 1e30;

// ---- Buffer textures (RGBA32F texels), read through the checked reads below.
uniform samplerBuffer u_nodes;      // two texels a node: (lo, first), (hi, count)
uniform samplerBuffer u_triangles;  // three a triangle, in BVH order: (corner a, material), (b, 0), (c, 0)
uniform samplerBuffer u_normals;    // three a triangle: the corners' unit normals (w 0)
uniform samplerBuffer u_materials;  // two a material: (kd, reflectivity), (ks, shininess)
uniform int u_node_count;           // nodes (0: no triangles); node 0 is the root
uniform int u_triangle_count;
uniform int u_material_count;

// ---- The camera (RayCamera) and the image size.
uniform vec3 u_eye;
uniform vec3 u_forward;  // unit, towards the target
uniform vec3 u_right;
uniform vec3 u_up;
uniform bool u_orthographic;
uniform float u_tan_half_fov_y;  // perspective: tan(fov_y / 2)
uniform float u_half_height;     // orthographic: half the view volume's height
uniform float u_near;            // camera rays start here (t_min, along forward)
uniform vec2 u_size;             // (width, height) in pixels

// ---- Spheres and planes (their hits come after the triangles': ties go to the triangle).
uniform int u_sphere_count;
uniform vec4 u_spheres[MAX_SPHERES];  // (centre, radius)
uniform int u_sphere_material[MAX_SPHERES];
uniform int u_plane_count;
uniform vec3 u_plane_point[MAX_PLANES];
uniform vec3 u_plane_normal[MAX_PLANES];  // unit
uniform int u_plane_material[MAX_PLANES];

// ---- The lights, as module 05's (the same host code sets them).
uniform int u_light_count;
uniform int u_light_type[MAX_LIGHTS];  // 0 ambient, 1 directional, 2 point, 3 spot
uniform vec3 u_light_color[MAX_LIGHTS];
uniform float u_light_intensity[MAX_LIGHTS];
uniform vec3 u_light_position[MAX_LIGHTS];
uniform vec3 u_light_direction[MAX_LIGHTS];  // unit, the way the light travels
uniform float u_light_inner_degrees[MAX_LIGHTS];
uniform float u_light_outer_degrees[MAX_LIGHTS];

// ---- The tracer's settings (TraceSettings) and the rest of the scene.
uniform vec3 u_background;
uniform int u_max_depth;    // mirror bounces after the camera ray (0: none)
uniform int u_guard;        // SelfIntersection: 0 Offset, 1 TMin, 2 None
uniform float u_epsilon;    // the offset or t_min of secondary rays, in world units
uniform bool u_watertight;  // true: the watertight triangle test, false: Moller-Trumbore

// ---- What the framework's main() shows.
bool g_read_out_of_bounds = false;  // set by a checked read outside its buffer (CHECKED_READS 1)
int g_nodes_visited = 0;            // boxes tested: one per node_lo call

// ---- The checked reads. Indices are texels' owners (node i, triangle i, material m), not texels.
#if CHECKED_READS
// Whether 0 <= i < count; if not, notes the out-of-bounds read.
bool read_in_bounds(int i, int count) {
  if (i >= 0 && i < count) return true;
  g_read_out_of_bounds = true;
  return false;
}
#endif

vec4 node_texel(int i, int half_index) {
#if CHECKED_READS
  if (!read_in_bounds(i, u_node_count)) return vec4(0.0);
#endif
  return texelFetch(u_nodes, 2 * i + half_index);
}

// The lower corner of node i's box (counts one box tested).
vec3 node_lo(int i) {
  ++g_nodes_visited;
  return node_texel(i, 0).xyz;
}
// The upper corner of node i's box.
vec3 node_hi(int i) {
  return node_texel(i, 1).xyz;
}
// A leaf's first triangle; an interior node's second child.
int node_first(int i) {
  return int(node_texel(i, 0).w);
}
// A leaf's triangle count (> 0); 0 for an interior node (its first child is node i + 1).
int node_count(int i) {
  return int(node_texel(i, 1).w);
}

vec4 triangle_texel(samplerBuffer buffer, int i, int k) {
#if CHECKED_READS
  if (!read_in_bounds(i, u_triangle_count) || !read_in_bounds(k, 3)) return vec4(0.0);
#endif
  return texelFetch(buffer, 3 * i + k);
}

// Corner k (0: a, 1: b, 2: c) of triangle i (i: its position in BVH order).
vec3 triangle_corner(int i, int k) {
  return triangle_texel(u_triangles, i, k).xyz;
}
// Triangle i's material (an index for material_kd, ...).
int triangle_material(int i) {
  return int(triangle_texel(u_triangles, i, 0).w);
}
// The unit normal at corner k of triangle i.
vec3 triangle_normal(int i, int k) {
  return triangle_texel(u_normals, i, k).xyz;
}

vec4 material_texel(int m, int half_index) {
#if CHECKED_READS
  if (!read_in_bounds(m, u_material_count)) return vec4(0.0);
#endif
  return texelFetch(u_materials, 2 * m + half_index);
}

vec3 material_kd(int m) {
  return material_texel(m, 0).xyz;
}
vec3 material_ks(int m) {
  return material_texel(m, 1).xyz;
}
float material_shininess(int m) {
  return material_texel(m, 1).w;
}
// The mirror's share in [0, 1].
float material_reflectivity(int m) {
  return material_texel(m, 0).w;
}

// What the framework found where a ray hit (contracts/ray_tracing.h's SurfaceHit).
struct SurfaceHit {
  bool found;
  float t;
  vec3 point;
  vec3 normal;  // unit, the surface's (interpolated for meshes): not flipped to the ray
  vec3 kd;      // diffuse colour
  vec3 ks;      // specular colour
  float shininess;
  float reflectivity;  // the mirror's share in [0, 1]
};

// v / |v|, or zero for a zero-length, NaN or infinite v (contracts/shading.h).
vec3 safe_normalize(vec3 v) {
  float len2 = dot(v, v);
  if (isnan(len2) || !(len2 > 1e-30) || !(len2 < 3.0e38)) return vec3(0.0);
  return v / sqrt(len2);
}

// glm::min(v, kMaxRadiance) per channel (a NaN channel stays NaN, as in the C++).
vec3 cap_radiance(vec3 v) {
  return vec3(kMaxRadiance < v.x ? kMaxRadiance : v.x, kMaxRadiance < v.y ? kMaxRadiance : v.y,
              kMaxRadiance < v.z ? kMaxRadiance : v.z);
}

// Module 05's spot cone: smoothstep from the outer to the inner angle (a hard edge when they meet).
float spot_factor(int light, vec3 to_light) {
  float c = dot(-to_light, u_light_direction[light]);
  float c_in = cos(radians(u_light_inner_degrees[light]));
  float c_out = cos(radians(u_light_outer_degrees[light]));
  if (c_in <= c_out) return c >= c_out ? 1.0 : 0.0;
  float t = clamp((c - c_out) / (c_in - c_out), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// std::pow(x, s) for x >= 0: x^0 = 1 also for x = 0 (GLSL's pow(0, s) is undefined for s <= 0).
float specular_power(float x, float s) {
  if (s == 0.0) return 1.0;
  if (x == 0.0) return s > 0.0 ? 0.0 : kInfinity;
  return pow(x, s);
}

// What light `light` contributes at surface `s` seen from unit `to_eye` where it is not blocked
// (the C++ light_sample): the colour; to_light (unit; zero for ambient light, and for a light at the
// point, which then gives black) and the distance to the light (kInfinity for a directional light).
// Ambient: kd radiance; otherwise Lambert plus Blinn-Phong with the normal flipped to face to_eye.
vec3 light_sample(int light, SurfaceHit s, vec3 to_eye, out vec3 to_light, out float distance) {
  to_light = vec3(0.0);
  distance = 0.0;
  vec3 radiance = u_light_color[light] * u_light_intensity[light];
  int type = u_light_type[light];
  if (type == 0) return cap_radiance(s.kd * radiance);
  if (type == 1) {
    to_light = -u_light_direction[light];
    distance = kInfinity;
  } else {
    vec3 v = u_light_position[light] - s.point;
    float d = sqrt(dot(v, v));
    if (isnan(d) || isinf(d) || !(d > 0.0)) return vec3(0.0);  // a light at the point
    distance = d;
    to_light = v / d;
    radiance /= max(d * d, kMinDistanceSquared);
    if (type == 3) radiance *= spot_factor(light, to_light);
  }
  radiance = cap_radiance(radiance);
  vec3 n = dot(s.normal, to_eye) < 0.0 ? -s.normal : s.normal;
  float n_dot_l = dot(n, to_light);
  if (isnan(n_dot_l) || !(n_dot_l > 0.0)) return vec3(0.0);  // behind the surface as the eye sees it
  vec3 h = safe_normalize(to_light + to_eye);
  float n_dot_h = dot(n, h);
  float specular = specular_power(n_dot_h > 0.0 ? n_dot_h : 0.0, s.shininess);
  return (s.kd * n_dot_l + s.ks * specular) * radiance;
}

// You write it in ray_tracing.frag: the colour seen through window position `window_position`
// (gl_FragCoord.xy, a pixel centre), each channel in [0, 1].
vec3 trace_pixel(vec2 window_position);

// What the framework's main() writes for trace_pixel's colour c: c (alpha 1); with NODES_VIEW 1 the
// boxes tested, exactly up to 65535: red the count / 256 and green the count % 256, each / 255 (an
// 8-bit target stores both exactly); magenta after a read outside its buffer.
vec4 framework_color(vec3 c) {
#if NODES_VIEW
  int nodes = clamp(g_nodes_visited, 0, 65535);
  vec4 color = vec4(float(nodes / 256) / 255.0, float(nodes % 256) / 255.0, 0.0, 1.0);
#else
  vec4 color = vec4(c, 1.0);
#endif
#if CHECKED_READS
  if (g_read_out_of_bounds) color = vec4(1.0, 0.0, 1.0, 1.0);
#endif
  return color;
}

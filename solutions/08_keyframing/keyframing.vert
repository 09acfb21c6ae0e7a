#version 330 core
// Module 08 — the GL version's vertex shader (student file); see framework/contracts/keyframing.h.
// It evaluates the node's tracks at u_time (the same rules as the C++ 08.1-08.6) and composes the
// world matrix of node u_node from its chain of ancestors.

uniform sampler2D u_keys;  // RGBA32F, one row a track (layout in keyframing.h)
uniform int u_key_rows;    // texture rows a track's row wraps over
uniform int u_node_count;
uniform int u_parent[MAX_NODES];
uniform vec3 u_rest_translation[MAX_NODES];
uniform vec4 u_rest_rotation[MAX_NODES];
uniform vec3 u_rest_scale[MAX_NODES];
uniform ivec4 u_node_tracks[MAX_NODES];  // rows of the translation, rotation, scale, colour track; -1 none
uniform float u_time;
uniform int u_override;  // -1: as authored; else 0 step, 1 linear, 2 Catmull-Rom, 3 centripetal, 4 cubic
uniform int u_skinned;    // 1: a skinned mesh (08.8), drawn with skinning_matrix
uniform int u_joint_count;
uniform int u_joint_nodes[MAX_JOINTS];    // the skin's joints (nodes)
uniform mat4 u_inverse_binds[MAX_JOINTS];  // one a joint

const float kMinQuaternionLength2 = MIN_QUATERNION_LENGTH2;  // the contract's (keyframing.h), as a define
const float kSlerpDotThreshold = SLERP_DOT_THRESHOLD;          // the contract's, as a define
const float kMinWeightSum = MIN_WEIGHT_SUM;                    // the contract's, as a define

// ---- The key texture (given).
vec4 key_texel(int row, int column) {
  return texelFetch(u_keys, ivec2(column % KEY_TEXTURE_WIDTH, row * u_key_rows + column / KEY_TEXTURE_WIDTH), 0);
}
int key_count(int row) {
  return int(key_texel(row, 0).x);
}
float key_time(int row, int k) {
  return key_texel(row, 1 + k).x;
}
vec4 key_value(int row, int k) {
  return key_texel(row, 1 + key_count(row) + k);
}
vec4 key_in_tangent(int row, int k) {
  return key_texel(row, 1 + 2 * key_count(row) + k);
}
vec4 key_out_tangent(int row, int k) {
  return key_texel(row, 1 + 3 * key_count(row) + k);
}

// 08.1 The key interval of t by binary search: k and u as find_key_interval.
void find_key_interval(int row, float t, out int k, out float u) {
  int n = key_count(row);
  k = 0;
  u = 0.0;
  if (n < 2 || !(t > key_time(row, 0))) return;
  if (t >= key_time(row, n - 1)) {
    k = n - 2;
    u = 1.0;
    return;
  }
  int lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    int mid = lo + (hi - lo) / 2;
    if (key_time(row, mid) <= t)
      lo = mid;
    else
      hi = mid;
  }
  k = lo;
  float a = key_time(row, lo), b = key_time(row, lo + 1);
  u = clamp((t - a) / (b - a), 0.0, 1.0);
}

// 08.3 The cubic Hermite segment.
vec4 hermite(vec4 p0, vec4 m0, vec4 p1, vec4 m1, float u) {
  float u2 = u * u, u3 = u2 * u;
  return (2.0 * u3 - 3.0 * u2 + 1.0) * p0 + (u3 - 2.0 * u2 + u) * m0 + (-2.0 * u3 + 3.0 * u2) * p1 +
         (u3 - u2) * m1;
}

// d^alpha with 0^0 = 1 (GLSL's pow(0, 0) is undefined).
float knot(vec4 d, float alpha) {
  return alpha == 0.0 ? 1.0 : pow(length(d), alpha);
}

// 08.3 Catmull-Rom from p1 to p2 (alpha 0 uniform, 0.5 centripetal).
vec4 catmull_rom(vec4 p0, vec4 p1, vec4 p2, vec4 p3, float u, float alpha) {
  float d1 = knot(p2 - p1, alpha);
  if (!(d1 > 0.0)) return p1;
  float d0 = knot(p1 - p0, alpha), d2 = knot(p3 - p2, alpha);
  if (!(d0 > 0.0)) d0 = d1;
  if (!(d2 > 0.0)) d2 = d1;
  vec4 m1 = d1 * ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1);
  vec4 m2 = d1 * ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2);
  return hermite(p1, m1, p2, m2, u);
}

// 08.4 q / |q|; the identity for the zero or a non-finite quaternion.
vec4 normalize_quaternion(vec4 q) {
  float len2 = dot(q, q);
  if (!(len2 > kMinQuaternionLength2) || isinf(len2) || isnan(len2)) return vec4(0.0, 0.0, 0.0, 1.0);
  return q / sqrt(len2);
}

// 08.4 Slerp along the shortest path, normalised lerp for nearly parallel keys.
vec4 slerp(vec4 a, vec4 b, float u) {
  float c = dot(a, b);
  if (c < 0.0) {
    b = -b;
    c = -c;
  }
  if (c > kSlerpDotThreshold) return normalize_quaternion((1.0 - u) * a + u * b);
  float theta = acos(c);
  return normalize_quaternion((sin((1.0 - u) * theta) * a + sin(u * theta) * b) / sin(theta));
}

// 08.5 Smoothstep easing of u clamped to [0, 1].
float ease_in_out(float u) {
  float x = clamp(u, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

vec4 same_hemisphere(vec4 v, vec4 reference) {
  return dot(v, reference) < 0.0 ? -v : v;
}

// 08.7 The track in `row` at time t (sample_track's rules).
vec4 sample_track(int row, float t) {
  vec4 header = key_texel(row, 0);
  int n = int(header.x);
  int method = u_override >= 0 ? u_override : int(header.y);
  bool rotation = int(header.w) == 1;
  vec4 value = key_value(row, 0);
  if (n > 1) {
    int k;
    float u;
    find_key_interval(row, t, k, u);
    if (int(header.z) == 1) u = ease_in_out(u);
    vec4 a = key_value(row, k), b = key_value(row, k + 1);
    if (method == 0) {
      value = u < 1.0 ? a : b;
    } else if (method == 1) {
      value = rotation ? slerp(a, b, u) : (1.0 - u) * a + u * b;
    } else if (method == 4) {
      float dt = key_time(row, k + 1) - key_time(row, k);
      value = hermite(a, dt * key_out_tangent(row, k), b, dt * key_in_tangent(row, k + 1), u);
    } else {
      vec4 p2 = rotation ? same_hemisphere(b, a) : b;
      vec4 p0 = k > 0 ? key_value(row, k - 1) : 2.0 * a - p2;
      vec4 p3 = k + 2 < n ? key_value(row, k + 2) : 2.0 * p2 - a;
      if (rotation) {
        p0 = same_hemisphere(p0, a);
        p3 = same_hemisphere(p3, p2);
      }
      value = catmull_rom(p0, a, p2, p3, u, method == 3 ? 0.5 : 0.0);
    }
  }
  return rotation ? normalize_quaternion(value) : value;
}

// 08.7 The rotation matrix of unit quaternion q = (x, y, z, w).
mat4 rotation_matrix(vec4 q) {
  float x = q.x, y = q.y, z = q.z, w = q.w;
  return mat4(vec4(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y), 0.0),
              vec4(2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x), 0.0),
              vec4(2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y), 0.0),
              vec4(0.0, 0.0, 0.0, 1.0));
}

// 08.7 The node's local matrix T * R * S at time t (its tracks, or its rest pose).
mat4 node_local(int node, float t) {
  ivec4 tracks = u_node_tracks[node];
  vec3 translation = tracks.x >= 0 ? sample_track(tracks.x, t).xyz : u_rest_translation[node];
  vec4 rotation = tracks.y >= 0 ? sample_track(tracks.y, t) : u_rest_rotation[node];
  vec3 scale = tracks.z >= 0 ? sample_track(tracks.z, t).xyz : u_rest_scale[node];
  mat4 m = rotation_matrix(normalize_quaternion(rotation));
  m[0] *= scale.x;
  m[1] *= scale.y;
  m[2] *= scale.z;
  m[3] = vec4(translation, 1.0);
  return m;
}

// 08.7 The world matrix of `node` at time t: the product of the locals from the root down.
mat4 node_world(int node, float t) {
  mat4 world = mat4(1.0);
  int n = node;
  for (int guard = 0; guard < MAX_NODES && n >= 0; ++guard) {
    world = node_local(n, t) * world;
    n = u_parent[n];
  }
  return world;
}

// 08.7 The node's colour track at time t; false when it has none.
bool node_color(int node, float t, out vec4 color) {
  int row = u_node_tracks[node].w;
  color = vec4(1.0);
  if (row < 0) return false;
  color = sample_track(row, t);
  return true;
}

// 08.8 Joint j's matrix at time t: its node's world matrix times its inverse bind matrix.
mat4 joint_matrix(int j, float t) {
  return node_world(u_joint_nodes[j], t) * u_inverse_binds[j];
}

// 08.8 Linear blend skinning: the joint matrices weighted, the weights renormalised (skinning_matrix).
mat4 skinning_matrix(vec4 joints, vec4 weights, float t) {
  mat4 sum = mat4(0.0);
  float total = 0.0;
  for (int i = 0; i < 4; ++i) {
    float w = weights[i];
    int j = int(joints[i]);
    if (!(w > 0.0) || isinf(w) || j < 0 || j >= u_joint_count) continue;
    sum += w * joint_matrix(j, t);
    total += w;
  }
  if (!(total > kMinWeightSum)) return mat4(1.0);
  return sum * (1.0 / total);
}

// The inverse transpose of m; zero when m is singular or not finite.
mat3 normal_matrix(mat3 m) {
  float det = determinant(m);
  if (det == 0.0 || isinf(det) || isnan(det)) return mat3(0.0);
  return transpose(inverse(m));
}

#if POSE_PASS == 1
// ---- The framework's pose-for-pose pass (given): one point per (time, node, column).
layout(location = 0) in vec4 a_sample;  // time, node, column (0-3 world, 4 colour), row
uniform vec2 u_pose_size;
flat out vec4 v_value;

void main() {
  float t = a_sample.x;
  int node = int(a_sample.y);
  int column = int(a_sample.z);
  vec4 color;
  if (column < 4)
    v_value = node_world(node, t)[column];
  else
    v_value = node_color(node, t, color) ? color : vec4(-1.0);
  float x = float(node * 5 + column) + 0.5, y = a_sample.w + 0.5;
  gl_Position = vec4(2.0 * x / u_pose_size.x - 1.0, 2.0 * y / u_pose_size.y - 1.0, 0.0, 1.0);
}
#elif POSE_PASS == 2
// ---- The framework's skinning pass (given): one point per (time, influences, column) of
// skinning_matrix.
layout(location = 0) in vec4 a_sample;  // time, influences, column (0-3), row
layout(location = 3) in vec4 a_joints;
layout(location = 4) in vec4 a_weights;
uniform vec2 u_pose_size;
flat out vec4 v_value;

void main() {
  v_value = skinning_matrix(a_joints, a_weights, a_sample.x)[int(a_sample.z)];
  float x = a_sample.y * 4.0 + a_sample.z + 0.5, y = a_sample.w + 0.5;
  gl_Position = vec4(2.0 * x / u_pose_size.x - 1.0, 2.0 * y / u_pose_size.y - 1.0, 0.0, 1.0);
}
#else
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec4 a_joints;   // skinned meshes: four joints (whole numbers)
layout(location = 4) in vec4 a_weights;  // and their weights
uniform mat4 u_clip_from_world;
uniform mat4 u_model;
uniform int u_node;  // -1: a static object (world = identity)
out vec3 v_normal;
out vec4 v_color;

void main() {
  mat4 world = u_skinned == 1 ? skinning_matrix(a_joints, a_weights, u_time)
                              : (u_node >= 0 ? node_world(u_node, u_time) : mat4(1.0));
  vec4 color;
  v_color = (u_node >= 0 && node_color(u_node, u_time, color)) ? color : a_color;
  v_normal = normal_matrix(mat3(world)) * normal_matrix(mat3(u_model)) * a_normal;
  gl_Position = u_clip_from_world * (world * (u_model * vec4(a_position, 1.0)));
}
#endif

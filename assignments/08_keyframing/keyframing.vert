#version 330 core
// Module 08 — the GL version's vertex shader (your file); see framework/contracts/keyframing.h.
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

// 08.7 (08.1 in GLSL) The key interval of t by binary search: k and u as find_key_interval.
void find_key_interval(int row, float t, out int k, out float u) {
  // TODO(08.7): 08.1's binary search over key_time(row, i). The placeholder: the first interval, u = 0.
  k = 0;
  u = 0.0;
}

// 08.7 (08.3) The cubic Hermite segment.
vec4 hermite(vec4 p0, vec4 m0, vec4 p1, vec4 m1, float u) {
  // TODO(08.7): as 08.3's hermite. The placeholder gives p0.
  return p0;
}

// d^alpha with catmull_rom's 0^0 rule (contracts/keyframing.h); GLSL's pow(0, 0) is undefined.
float knot(vec4 d, float alpha) {
  return alpha == 0.0 ? 1.0 : pow(length(d), alpha);
}

// 08.7 (08.3) Catmull-Rom from p1 to p2 (alpha 0 uniform, 0.5 centripetal).
vec4 catmull_rom(vec4 p0, vec4 p1, vec4 p2, vec4 p3, float u, float alpha) {
  // TODO(08.7): as 08.3's catmull_rom (use knot() for d^alpha). The placeholder gives p1.
  return p1;
}

// 08.7 (08.4) q / |q|, as normalize_quaternion in contracts/keyframing.h.
vec4 normalize_quaternion(vec4 q) {
  // TODO(08.7): as 08.4's normalize_quaternion. The placeholder returns q.
  return q;
}

// 08.7 (08.4) Slerp along the shortest path, as slerp in contracts/keyframing.h.
vec4 slerp(vec4 a, vec4 b, float u) {
  // TODO(08.7): as 08.4's slerp. The placeholder gives a.
  return a;
}

// 08.7 (08.5) Ease-in/out, as ease_in_out in contracts/keyframing.h.
float ease_in_out(float u) {
  // TODO(08.7): as 08.5's ease_in_out. The placeholder leaves u.
  return u;
}

vec4 same_hemisphere(vec4 v, vec4 reference) {
  return dot(v, reference) < 0.0 ? -v : v;
}

// 08.7 The track in `row` at time t (sample_track's rules).
vec4 sample_track(int row, float t) {
  // TODO(08.7): as 08.6's sample_track, from the header texel and u_override. The placeholder is key 0.
  return key_value(row, 0);
}

// 08.7 The rotation matrix of unit quaternion q = (x, y, z, w).
mat4 rotation_matrix(vec4 q) {
  // TODO(08.7): the rotation matrix of q = (x, y, z, w). The placeholder is the identity.
  return mat4(1.0);
}

// 08.7 The node's local matrix T * R * S at time t (its tracks, or its rest pose).
mat4 node_local(int node, float t) {
  // TODO(08.7): T * R * S from the node's tracks (u_node_tracks) or rest pose; placeholder: identity.
  return mat4(1.0);
}

// 08.7 The world matrix of `node` at time t: the product of the locals from the root down.
mat4 node_world(int node, float t) {
  // TODO(08.7): node_local from the root down via u_parent (<= MAX_NODES steps); placeholder: identity.
  return mat4(1.0);
}

// 08.7 The node's colour track at time t; false when it has none.
bool node_color(int node, float t, out vec4 color) {
  // TODO(08.7): the colour track (row u_node_tracks[node].w) at t, false without one; placeholder: none.
  color = vec4(1.0);
  return false;
}

// 08.8 Joint j's matrix at time t: its node's world matrix times its inverse bind matrix.
mat4 joint_matrix(int j, float t) {
  // TODO(08.8): as 08.8's joint_matrices, for joint j (node_world of u_joint_nodes[j], and
  // u_inverse_binds[j]). The placeholder gives the identity.
  return mat4(1.0);
}

// 08.8 Linear blend skinning: the joint matrices weighted, the weights renormalised (skinning_matrix).
mat4 skinning_matrix(vec4 joints, vec4 weights, float t) {
  // TODO(08.8): as 08.8's skinning_matrix, over the four (joint, weight) pairs, with joint_matrix.
  // The placeholder leaves the vertex unskinned.
  return mat4(1.0);
}

// normal_matrix of contracts/keyframing.h, on a mat3 (given).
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

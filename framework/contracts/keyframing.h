#pragma once
// Module 08 — Keyframing. The student's contract: the functions declared here are the ones you write,
// in assignments/08_keyframing/ (C++ for the CPU version), together with the GL version's shaders
// keyframing.vert and keyframing.frag in the same folder. Do not change this file.
//
// The CPU version draws with your rasterizer of modules 02-04
// (framework/modules/software_pipeline/pipeline.h).
//
// A scene's `animation` section (data/scenes/README.md) is a scene graph: nodes with a translation T,
// a rotation R (a unit quaternion, x, y, z, w as in glTF) and a scale S, each with an optional parent
// (earlier in the list) and an optional mesh (one of the scene's objects, so several nodes can draw
// the same mesh: instancing). Keyframe tracks animate a node's translation, rotation, scale or colour.
// The semantics follow glTF 2.0 (Appendix C): STEP, LINEAR (slerp for rotations) and CUBICSPLINE;
// CATMULL_ROM and CATMULL_ROM_CENTRIPETAL are ours.
//
// Conventions (the CPU and the GL version follow the same ones):
//  - Values are glm::vec4: translation, scale and colour use x, y, z (colour also w, alpha), rotations
//    are (x, y, z, w) unit quaternions.
//  - A track's key times are finite and strictly increasing (the framework rejects anything else with
//    an error naming the track and the key). A track has at least one key.
//  - Time t before the first key clamps to the first key's value, after the last to the last key's;
//    an exact key time gives that key's value. A NaN time is treated as before the first key.
//  - The interval parameter u = (t - t_k) / (t_{k+1} - t_k) is in [0, 1]; easing (08.5) remaps it.
//  - Rotations: LINEAR is slerp along the shortest path (08.4); STEP gives the key itself; the cubic
//    methods interpolate the four components and normalise (glTF's rule for CUBICSPLINE). Every
//    rotation result is normalised with normalize_quaternion; the zero quaternion becomes the identity.
//  - local = T * R * S, world = parent's world * local (the root's world is its local); a mesh is
//    drawn with world * the object's own model matrix, its normals with the normal matrix (the inverse
//    transpose of the upper 3x3; zero when singular, e.g. at zero scale: then ambient light only).
//  - No NaN or infinity may come out of any function for finite inputs.
//
// Lighting (both versions, fixed, not a task): colour = kd * (kAmbient + (1 - kAmbient) max(0, N.L))
// with L = kLightDirection (towards the light, world space), N the unit world normal (zero: ambient
// only), kd the node's colour track value or the mesh's vertex colour; clamped to [0, 1].
//
// The GL version (student files keyframing.vert / keyframing.frag, #version 330 core): the vertex
// shader evaluates the same tracks at u_time and composes the world matrix of node u_node from its
// chain of ancestors, so the two versions can be compared pose for pose and pixel for pixel.
//   vertex inputs: layout(location = 0) in vec3 a_position;  object space
//                  layout(location = 1) in vec3 a_normal;    object space (zero without normals)
//                  layout(location = 2) in vec4 a_color;     the vertex colour
//                  layout(location = 3) in vec4 a_joints;    skinned meshes: VertexWeights::joints
//                                                            (whole numbers, as floats)
//                  layout(location = 4) in vec4 a_weights;   skinned meshes: VertexWeights::weights
//   uniforms: mat4 u_clip_from_world (the camera, for the pipeline viewport); mat4 u_model (the
//             object's own model matrix); int u_node (the node drawing this mesh, -1: a static object
//             that no node draws: world = identity); float u_time; int u_override (-1: each track's
//             own interpolation, else an Interpolation value for every track);
//             int u_node_count; int u_parent[MAX_NODES] (-1: root); vec3 u_rest_translation[MAX_NODES];
//             vec4 u_rest_rotation[MAX_NODES]; vec3 u_rest_scale[MAX_NODES]; ivec4 u_node_tracks[MAX_NODES]
//             (the key texture's row of the node's translation, rotation, scale and colour track, -1:
//             none); sampler2D u_keys (RGBA32F, read with texelFetch, one row a track, a row
//             wrapped over u_key_rows texture rows of KEY_TEXTURE_WIDTH texels: texel (c, row) lies at
//             (c % KEY_TEXTURE_WIDTH, row * u_key_rows + c / KEY_TEXTURE_WIDTH), so a track of any
//             length fits; key_texel() in keyframing.vert, given, reads it):
//               texel (0, row) = (key count n, interpolation, easing, path) as floats (enum values below),
//               texel (1 + k, row)      = (t_k, 0, 0, 0)      for k < n,
//               texel (1 + n + k, row)  = value k,
//               texel (1 + 2n + k, row) = in-tangent k, texel (1 + 3n + k, row) = out-tangent k (zero
//                                         unless the track is CUBICSPLINE).
//             Skinned meshes (08.8): int u_skinned (1: a skinned mesh, drawn with
//             skinning_matrix instead of node u_node's world); int u_joint_count; int
//             u_joint_nodes[MAX_JOINTS] (Skin::joints); mat4 u_inverse_binds[MAX_JOINTS].
//   defines: MAX_NODES and MAX_JOINTS 64; KEY_TEXTURE_WIDTH 4096; POSE_PASS 0, 1 or 2;
//   MIN_QUATERNION_LENGTH2, SLERP_DOT_THRESHOLD and MIN_WEIGHT_SUM (the constants below, so the shader
//   and the C++ share one definition). With POSE_PASS 1 (the framework's pose-for-pose pass) or 2 (its
//   skinning pass; given code in the shaders) the vertex shader draws one point per output texel
//   instead, writing the world matrix and the colour, or the skinning matrix, your functions compute;
//   the fragment shader passes them through. output: layout(location = 0) out vec4 frag_color, alpha 1.

#include <optional>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace gfxlab::keyframing {

/// How a track interpolates between keys (GL: the integer values).
enum class Interpolation { Step = 0, Linear = 1, CatmullRom = 2, Centripetal = 3, CubicSpline = 4 };
/// How a track remaps the interval parameter u (08.5).
enum class Easing { None = 0, EaseInOut = 1 };
/// What a track animates.
enum class Path { Translation = 0, Rotation = 1, Scale = 2, Color = 3 };

/// dot(q, q) at or below this is the zero quaternion (normalize_quaternion gives the identity).
inline constexpr float kMinQuaternionLength2 = 1e-20f;
/// slerp falls back to normalised lerp when |dot(a, b)| is above this (nearly parallel keys).
inline constexpr float kSlerpDotThreshold = 0.9995f;
/// The fixed lighting of both versions.
inline constexpr float kAmbient = 0.25f;
inline const glm::vec3 kLightDirection{0.36f, 0.8f, 0.48f};  ///< unit, towards the light
/// The most nodes a scene graph may have (the GL version's uniform arrays).
inline constexpr int kMaxNodes = 64;
/// The most joints a skin may have (the GL version's u_joint_nodes and u_inverse_binds arrays).
inline constexpr int kMaxJoints = kMaxNodes;
/// The key texture's width in texels: a track's row wraps onto further texture rows past it.
inline constexpr int kKeyTextureWidth = 4096;
/// Skin weights summing to this or less (after negative and non-finite ones count as zero) leave the
/// vertex unskinned: skinning_matrix gives the identity.
inline constexpr float kMinWeightSum = 1e-6f;

/// Where time t falls among a track's keys: t is in [times[index], times[index + 1]] at parameter
/// u = (t - times[index]) / (times[index + 1] - times[index]).
struct KeyInterval {
  std::size_t index = 0;
  float u = 0;
};

/// One keyframe track (parsed and validated by the framework).
struct Track {
  std::string name;  ///< for messages: "arm.rotation"
  int node = 0;      ///< index into Animation::nodes
  Path path = Path::Translation;
  Interpolation interpolation = Interpolation::Linear;
  Easing easing = Easing::None;
  std::vector<float> times;                          ///< strictly increasing, at least one
  std::vector<glm::vec4> values;                     ///< one per key
  std::vector<glm::vec4> in_tangents, out_tangents;  ///< one per key (units per second), or empty
};

/// A node of the scene graph with its rest pose (used where it has no track).
struct Node {
  std::string name;
  int parent = -1;  ///< an earlier node, or -1 for a root
  glm::vec3 translation{0.0f};
  glm::vec4 rotation{0, 0, 0, 1};  ///< unit (x, y, z, w)
  glm::vec3 scale{1.0f};
  int mesh = -1;  ///< index into the scene's objects, or -1
};

/// A scene's animation: the nodes (parents before children) and the tracks.
struct Animation {
  float duration = 0;  ///< seconds (the viewer's time range; tracks may be longer or shorter)
  std::vector<Node> nodes;
  std::vector<Track> tracks;
};

/// A node evaluated at some time.
struct NodePose {
  glm::mat4 local{1.0f};
  glm::mat4 world{1.0f};
  glm::mat3 normal{1.0f};  ///< normal_matrix(world)
  bool has_color = false;  ///< the node has a colour track
  glm::vec4 color{1.0f};   ///< its value (when has_color)
};

/// Every node evaluated at one time, in the order of Animation::nodes.
struct Pose {
  std::vector<NodePose> nodes;
};

/// A skin (glTF's): the nodes that are its joints and, for each, its inverse bind matrix, which takes
/// the mesh from its own (bind) space into the joint's space at the bind pose.
struct Skin {
  std::string name;                      ///< for messages
  std::vector<int> joints;               ///< indices into Animation::nodes
  std::vector<glm::mat4> inverse_binds;  ///< one per joint
};

/// One vertex's influences: up to four joints (indices into Skin::joints) and their weights, as
/// glTF's JOINTS_0 and WEIGHTS_0. Weights need not sum to one (skinning_matrix renormalises them).
struct VertexWeights {
  glm::ivec4 joints{0};
  glm::vec4 weights{0.0f};
};

/// 08.1 — The key interval of `times` (strictly increasing, at least one key) for time t, by binary
/// search (O(log n)): t <= times[0] (or NaN, or a single key) gives {0, 0}; t >= times.back() gives
/// {n - 2, 1}; otherwise the largest index with times[index] <= t, so an exact key time t = times[k]
/// gives {k, 0}; u as in KeyInterval, in [0, 1].
KeyInterval find_key_interval(const std::vector<float>& times, float t);

/// 08.2 — STEP: a for u < 1, b for u >= 1 (the clamped end of the last interval).
glm::vec4 interpolate_step(glm::vec4 a, glm::vec4 b, float u);

/// 08.2 — LINEAR: (1 - u) a + u b (exactly a at u = 0 and b at u = 1).
glm::vec4 interpolate_linear(glm::vec4 a, glm::vec4 b, float u);

/// 08.3 — The cubic Hermite segment from p0 to p1 with end tangents m0, m1 (per unit of u):
/// (2u^3 - 3u^2 + 1) p0 + (u^3 - 2u^2 + u) m0 + (-2u^3 + 3u^2) p1 + (u^3 - u^2) m1.
glm::vec4 hermite(glm::vec4 p0, glm::vec4 m0, glm::vec4 p1, glm::vec4 m1, float u);

/// 08.3 — glTF's CUBICSPLINE between key k (value p0, out-tangent b0) and key k + 1 (value p1,
/// in-tangent a1), interval length dt = t_{k+1} - t_k: hermite(p0, dt b0, p1, dt a1, u).
glm::vec4 cubic_spline(glm::vec4 p0, glm::vec4 out_tangent0, glm::vec4 p1, glm::vec4 in_tangent1, float dt,
                       float u);

/// 08.3 — The Catmull-Rom segment from p1 to p2 (p0 before, p3 after) with knot spacing
/// d_i = |p_{i+1} - p_i|^alpha (alpha 0: uniform, 0.5: centripetal; 0^0 = 1), as a Hermite segment:
///   m1 = d1 ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1),
///   m2 = d1 ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2),   result hermite(p1, m1, p2, m2, u).
/// (alpha 0 gives m1 = (p2 - p0) / 2, m2 = (p3 - p1) / 2.) Coincident points: p1 == p2 (d1 = 0)
/// gives p1; a zero d0 or d2 is replaced by d1. Distances are over all four components.
glm::vec4 catmull_rom(glm::vec4 p0, glm::vec4 p1, glm::vec4 p2, glm::vec4 p3, float u, float alpha);

/// 08.4 — q / |q| for a quaternion (x, y, z, w); the identity (0, 0, 0, 1) when dot(q, q) <=
/// kMinQuaternionLength2 or q is not finite.
glm::vec4 normalize_quaternion(glm::vec4 q);

/// 08.4 — Spherical linear interpolation of unit quaternions along the shortest path: when
/// dot(a, b) < 0, b is replaced by -b (q and -q are the same rotation); when the (new) dot is above
/// kSlerpDotThreshold, normalised lerp instead (sin theta -> 0); otherwise
/// (sin((1 - u) theta) a + sin(u theta) b) / sin theta with cos theta = dot. The result normalised
/// (normalize_quaternion). u = 0 gives a, u = 1 gives (the sign-corrected) b.
glm::vec4 slerp(glm::vec4 a, glm::vec4 b, float u);

/// 08.5 — Ease-in/out: the smoothstep remapping 3u^2 - 2u^3 of u clamped to [0, 1] (0 -> 0, 1 -> 1,
/// zero slope at both ends).
float ease_in_out(float u);

/// 08.6 — The track's value at time t, interpolated by `method` (the track's own when none):
///  - one key: that key's value;
///  - {k, u} = find_key_interval(times, t); u = ease_in_out(u) when the track's easing is EaseInOut;
///  - Step: interpolate_step(v_k, v_{k+1}, u); Linear: interpolate_linear, or slerp for rotations;
///  - CubicSpline: cubic_spline with the keys' tangents (zero tangents when the track has none);
///  - CatmullRom / Centripetal (alpha 0 / 0.5): catmull_rom(p0, v_k, v_{k+1}, p3, u, alpha) with
///    p0 = v_{k-1} (2 v_k - v_{k+1} at the first key) and p3 = v_{k+2} (2 v_{k+1} - v_k at the last).
///    For rotations, first v_{k+1} is negated when dot(v_k, v_{k+1}) < 0, then v_{k-1} when
///    dot(v_{k-1}, v_k) < 0 and v_{k+2} when dot(v_{k+2}, v_{k+1}) < 0 (one hemisphere);
///  - rotations are then normalised (normalize_quaternion) for every method.
glm::vec4 sample_track(const Track& track, float t, std::optional<Interpolation> method = std::nullopt);

/// 08.6 — The rotation matrix of unit quaternion q = (x, y, z, w) (the notes' formula; w the scalar).
glm::mat4 rotation_matrix(glm::vec4 q);

/// 08.6 — local = translate(translation) * rotation_matrix(rotation) * scale(scale).
glm::mat4 local_matrix(glm::vec3 translation, glm::vec4 rotation, glm::vec3 scale);

/// 08.6 — The normal matrix: the inverse transpose of world's upper 3x3; the zero matrix when that
/// is singular (determinant 0, e.g. zero scale) or not finite.
glm::mat3 normal_matrix(const glm::mat4& world);

/// 08.6 — The scene graph at time t: for each node, its rest T, R, S replaced by its tracks' values
/// (sample_track with `method`), local_matrix, world = parent's world * local (parents come first),
/// normal_matrix(world), and the colour track's value (has_color). One NodePose per node.
Pose evaluate_pose(const Animation& animation, float t, std::optional<Interpolation> method = std::nullopt);

/// 08.8 — The skin's joint matrices at `pose` (evaluate_pose's): for joint j,
/// pose.nodes[skin.joints[j]].world * skin.inverse_binds[j] (bind space to world space).
std::vector<glm::mat4> joint_matrices(const Skin& skin, const Pose& pose);

/// 08.8 — Linear blend skinning: the vertex's matrix sum_i w_i J[joints_i] / sum_i w_i over its four
/// influences, J the joint matrices. A negative or non-finite weight, or one whose joint index is not
/// in J, counts as zero; when the weights left sum to kMinWeightSum or less, the identity. The
/// skinned position is M p and the normal normal_matrix(M) n.
glm::mat4 skinning_matrix(const std::vector<glm::mat4>& joint_matrices, const VertexWeights& vertex);

}  // namespace gfxlab::keyframing

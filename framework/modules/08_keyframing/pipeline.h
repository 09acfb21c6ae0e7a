#pragma once
// Module 08's framework side, shared by its CPU and GL versions, its ground truth, checks and tests.
//
//   scene --parse_animation (motions sampled at keys_per_second)--> nodes + tracks
//   CPU: evaluate_pose (08.1-08.6, your C++) --> per drawn mesh: clip = clip_from_world * world * model * p,
//        normal matrix (08.6); a skinned mesh: world = skinning_matrix(joint_matrices) per vertex (08.8)
//        --> software::draw (your 02-04 rasterizer), fixed lighting per pixel
//   GL:  the key texture and node uniforms --> keyframing.vert evaluates the tracks at u_time and
//        composes node u_node's world matrix (08.7, your GLSL), or a skinned vertex's blend of its
//        joints' matrices (08.8) --> keyframing.frag, the same lighting
//   GL pose pass (POSE_PASS 1): one point per (sample time, node, column) into an RGBA32F target,
//        read back and compared with the CPU's pose.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "contracts/keyframing.h"
#include "core/stage_log.h"
#include "geometry/pipeline.h"
#include "image/image.h"
#include "module_api/gl_session.h"
#include "modules/08_keyframing/scene.h"
#include "scene/camera.h"
#include "scene/objects.h"

namespace gfxlab::keyframing {

/// One mesh to draw: a node drawing an object (instancing: several nodes may draw one object), or
/// an object no node draws (static, world = identity).
struct DrawItem {
  int node = -1;  ///< -1: static
  std::size_t object = 0;
  int skin = -1;  ///< into SceneAnimation::skins: drawn by that skin (08.8), -1: by the node
};

/// A scene ready to draw at any time: objects, animation, camera and what to draw.
struct PreparedAnimation {
  std::shared_ptr<const std::vector<SceneObject>> objects;
  SceneAnimation animation;
  Camera camera;
  std::vector<DrawItem> draws;
};

/// Parses what the scene needs (objects, camera, animation at keys_per_second).
PreparedAnimation prepare_animation(const Scene& scene, int keys_per_second);

/// The camera's world-to-clip matrix for a width x height image, re-expressed for `viewport`.
glm::mat4 clip_from_world(const Camera& camera, int width, int height, const PipelineViewport& viewport);

/// The fixed lighting of keyframing.h for kd and a world normal of any length.
glm::vec3 fixed_lighting(glm::vec3 kd, glm::vec3 normal);

/// The functions the CPU version draws with beside the pose: the student's 08.6 normal_matrix and
/// 08.8 skinning (the default), or the truth's own.
struct PoseDrawing {
  glm::mat3 (*normal_matrix)(const glm::mat4& model) = keyframing::normal_matrix;
  std::vector<glm::mat4> (*joint_matrices)(const Skin& skin, const Pose& pose) = keyframing::joint_matrices;
  glm::mat4 (*skinning_matrix)(const std::vector<glm::mat4>& joints,
                               const VertexWeights& vertex) = keyframing::skinning_matrix;
};

/// The CPU version: draws `pose` (one NodePose per node) into `framebuffer` (its depth buffer is
/// cleared here): a node's mesh with its world matrix, a skinned mesh with each vertex's
/// skinning_matrix of the skin's joint_matrices, normals by normal_matrix (`with`: the student's unless
/// the truth passes its own). Logs what ran.
void draw_pose_cpu(const PreparedAnimation& prepared, const Pose& pose, Framebuffer& framebuffer,
                   StageLog& log, const PoseDrawing& with = {});

/// A skinned mesh's vertices at `pose`, in world space: skinning_matrix(joint_matrices(skin, pose),
/// weights[v]) * model * p (`with`: the student's functions unless the truth passes its own).
std::vector<glm::vec3> skinned_positions(const PreparedAnimation& prepared, const SkinnedMesh& mesh,
                                         const Pose& pose, const PoseDrawing& with = {});

/// The GL version: draws the scene at `time` with the student's keyframing.vert / .frag into the bound
/// target of width x height. Logs what ran.
void draw_gl(const PreparedAnimation& prepared, float time, std::optional<Interpolation> method, int width,
             int height, GlSession& gl, const std::string& module_folder, StageLog& log);

/// The GL pose pass: for each time and node, the world matrix (columns 0-3) and the colour (column 4;
/// (-1, -1, -1, -1) without a colour track) as the student's keyframing.vert evaluates them, read back
/// from an RGBA32F target. Index: (time index * nodes + node) * 5 + column.
std::vector<glm::vec4> gl_pose_pass(const PreparedAnimation& prepared, const std::vector<float>& times,
                                    std::optional<Interpolation> method, GlSession& gl,
                                    const std::string& module_folder);

/// The GL skinning pass: for each time and each of `influences`, the skinning matrix the student's
/// keyframing.vert computes for `skin`'s joints at that time, read back from an RGBA32F target.
/// Index: time index * influences + influence.
std::vector<glm::mat4> gl_skin_pass(const PreparedAnimation& prepared, const SkinnedMesh& skin,
                                    const std::vector<float>& times,
                                    const std::vector<VertexWeights>& influences, GlSession& gl,
                                    const std::string& module_folder);

}  // namespace gfxlab::keyframing

#pragma once
// Module 08's framework side, shared by its CPU and GL versions, its ground truth, checks and tests.
//
//   scene --parse_animation (motions sampled at keys_per_second)--> nodes + tracks
//   CPU: evaluate_pose (08.1-08.6, your C++) --> per drawn mesh: clip = clip_from_world * world * model * p,
//        normal matrix (08.6) --> software::draw (your 02-04 rasterizer), fixed lighting per pixel
//   GL:  the key texture and node uniforms --> keyframing.vert evaluates the tracks at u_time and
//        composes node u_node's world matrix (08.7, your GLSL) --> keyframing.frag, the same lighting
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

/// A model matrix's normal matrix: the student's 08.6 normal_matrix, or the truth's own.
using NormalMatrixOf = glm::mat3 (*)(const glm::mat4& model);

/// The CPU version: draws `pose` (one NodePose per node) into `framebuffer` (its depth buffer is
/// cleared here), the objects' model matrices' normals by `normal_matrix_of` (the student's 08.6 unless the
/// truth passes its own). Logs what ran.
void draw_pose_cpu(const PreparedAnimation& prepared, const Pose& pose, Framebuffer& framebuffer,
                   StageLog& log, NormalMatrixOf normal_matrix_of = normal_matrix);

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

}  // namespace gfxlab::keyframing

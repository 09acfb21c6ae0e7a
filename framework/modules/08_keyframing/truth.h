#pragma once
// Module 08's references, in double precision, written apart from the student's functions: the
// framework's own key search, interpolations, slerp and scene graph (to judge the value checks and
// the GL pose pass by), and the analytic pose of the sweep scenes' motions (the sweep's ground truth).

#include <functional>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "contracts/keyframing.h"
#include "modules/08_keyframing/scene.h"

namespace gfxlab::keyframing {

/// find_key_interval's rule, u in double.
struct ReferenceInterval {
  std::size_t index = 0;
  double u = 0;
};
ReferenceInterval reference_key_interval(const std::vector<float>& times, double t);

glm::dvec4 reference_hermite(glm::dvec4 p0, glm::dvec4 m0, glm::dvec4 p1, glm::dvec4 m1, double u);
glm::dvec4 reference_catmull_rom(glm::dvec4 p0, glm::dvec4 p1, glm::dvec4 p2, glm::dvec4 p3, double u,
                                 double alpha);
glm::dvec4 reference_normalize_quaternion(glm::dvec4 q);
glm::dvec4 reference_slerp(glm::dvec4 a, glm::dvec4 b, double u);
double reference_ease_in_out(double u);
/// sample_track's rule (keyframing.h), in double.
glm::dvec4 reference_sample_track(const Track& track, double t, std::optional<Interpolation> method);
glm::dmat4 reference_local_matrix(glm::dvec3 translation, glm::dvec4 rotation, glm::dvec3 scale);
glm::dmat3 reference_normal_matrix(const glm::dmat4& world);

/// One node at one time, in double.
struct ReferenceNodePose {
  glm::dmat4 world{1.0};
  bool has_color = false;
  glm::dvec4 color{1.0};
};

/// evaluate_pose's rule in double.
std::vector<ReferenceNodePose> reference_pose(const Animation& animation, double t,
                                              std::optional<Interpolation> method);

/// The exact pose at time t: as reference_pose, but every track made from a motion takes the
/// motion's analytic value instead.
std::vector<ReferenceNodePose> analytic_pose(const SceneAnimation& scene, double t);

/// joint_matrices' rule in double: worlds[joints[j]] * inverse_binds[j], for node world matrices `worlds`.
std::vector<glm::dmat4> reference_joint_matrices(const Skin& skin, const std::vector<glm::dmat4>& worlds);
/// skinning_matrix's rule in double.
glm::dmat4 reference_skinning_matrix(const std::vector<glm::dmat4>& joints, const VertexWeights& vertex);

/// A double pose as the float Pose the renderers draw.
Pose to_pose(const std::vector<ReferenceNodePose>& reference);

/// How far an evaluation is from the analytic motions over [0, duration].
struct MotionError {
  double max_position = 0;           ///< world units, the animated nodes' origins
  double mean_position = 0;          ///< world units
  double max_rotation_degrees = 0;   ///< the angle between the evaluated and the true world rotation
  double mean_rotation_degrees = 0;  ///< degrees
  std::size_t samples = 0;
};

/// `pose_at(t)` against analytic_pose at `samples` evenly spaced times in [0, duration] (both ends
/// included), over the nodes that motions animate (and their descendants).
MotionError motion_error(const SceneAnimation& scene, const std::function<Pose(float)>& pose_at, int samples);

}  // namespace gfxlab::keyframing

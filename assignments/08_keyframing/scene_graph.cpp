// 08.6 — Sampling a track and evaluating the scene graph at time t: local T * R * S matrices,
// world matrices composed from the root, normals by the inverse transpose. Your code goes here;
// see framework/contracts/keyframing.h.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "contracts/keyframing.h"

namespace gfxlab::keyframing {

glm::vec4 sample_track(const Track& track, float t, std::optional<Interpolation> method) {
  // TODO(08.6): the value at t, as contracts/keyframing.h says for sample_track; placeholder: key 0.
  (void)t, (void)method;
  return track.values.front();
}

glm::mat4 rotation_matrix(glm::vec4 q) {
  // TODO(08.6): the rotation matrix of unit quaternion (x, y, z, w). The placeholder is the identity.
  (void)q;
  return glm::mat4(1.0f);
}

glm::mat4 local_matrix(glm::vec3 translation, glm::vec4 rotation, glm::vec3 scale) {
  // TODO(08.6): translate * rotation_matrix * scale. The placeholder is the identity.
  (void)translation, (void)rotation, (void)scale;
  return glm::mat4(1.0f);
}

glm::mat3 normal_matrix(const glm::mat4& world) {
  // TODO(08.6): the normal matrix of contracts/keyframing.h; placeholder: the upper 3x3 (wrong).
  return glm::mat3(world);
}

Pose evaluate_pose(const Animation& animation, float t, std::optional<Interpolation> method) {
  // TODO(08.6): the pose at t, as contracts/keyframing.h says for evaluate_pose; placeholder: identity.
  (void)t, (void)method;
  Pose pose;
  pose.nodes.resize(animation.nodes.size());
  return pose;
}

}  // namespace gfxlab::keyframing

// 08.8 — Linear blend skinning: joint matrices from the scene graph, and each vertex's blend of them.
// Your code goes here; see framework/contracts/keyframing.h.
#include <cmath>

#include "contracts/keyframing.h"

namespace gfxlab::keyframing {

std::vector<glm::mat4> joint_matrices(const Skin& skin, const Pose& pose) {
  // TODO(08.8): for each joint j, the joint node's world matrix times its inverse bind matrix, as
  // contracts/keyframing.h says for joint_matrices; the placeholder gives identities.
  (void)pose;
  return std::vector<glm::mat4>(skin.joints.size(), glm::mat4(1.0f));
}

glm::mat4 skinning_matrix(const std::vector<glm::mat4>& joint_matrices, const VertexWeights& vertex) {
  // TODO(08.8): the weighted sum of the vertex's joint matrices with the weights renormalised, as
  // contracts/keyframing.h says for skinning_matrix; the placeholder leaves the vertex unskinned.
  (void)joint_matrices, (void)vertex;
  return glm::mat4(1.0f);
}

}  // namespace gfxlab::keyframing

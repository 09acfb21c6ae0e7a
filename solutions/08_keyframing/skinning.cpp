// 08.8 — Linear blend skinning: joint matrices from the scene graph, and each vertex's blend of them.
// See framework/contracts/keyframing.h.
#include <cmath>

#include "contracts/keyframing.h"

namespace gfxlab::keyframing {

std::vector<glm::mat4> joint_matrices(const Skin& skin, const Pose& pose) {
  std::vector<glm::mat4> out;
  out.reserve(skin.joints.size());
  for (std::size_t j = 0; j < skin.joints.size(); ++j)
    out.push_back(pose.nodes[static_cast<std::size_t>(skin.joints[j])].world * skin.inverse_binds[j]);
  return out;
}

glm::mat4 skinning_matrix(const std::vector<glm::mat4>& joint_matrices, const VertexWeights& vertex) {
  glm::mat4 sum(0.0f);
  float total = 0;
  for (int i = 0; i < 4; ++i) {
    const float w = vertex.weights[i];
    const int joint = vertex.joints[i];
    if (!(w > 0.0f) || !std::isfinite(w) || joint < 0 ||
        static_cast<std::size_t>(joint) >= joint_matrices.size())
      continue;
    sum += w * joint_matrices[static_cast<std::size_t>(joint)];
    total += w;
  }
  if (!(total > kMinWeightSum)) return glm::mat4(1.0f);
  return sum / total;
}

}  // namespace gfxlab::keyframing

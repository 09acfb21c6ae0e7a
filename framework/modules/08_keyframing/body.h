#pragma once
// Module 08: skins the framework makes for meshes and skeletons that bring none (08.8). A skin's
// bones are the rest pose's segments its joints move; a mesh's weights come from the distance to
// them, and a motion capture without a mesh gets a body of capsules around them.
//
//   skeleton_bones (a scene's skin) or a BVH's joint-to-child and End Site segments
//     --> bone_weights: each vertex's four nearest bones, 1 / d^4
//     --> capsule_body: one capsule a bone, one mesh, its vertices weighted to their own bone

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "contracts/keyframing.h"
#include "scene/objects.h"

namespace gfxlab::keyframing {

/// A bone: the rest-pose segment from `head` to `tail` (world space) that joint `joint` (an index
/// into Skin::joints) moves.
struct Bone {
  int joint = 0;
  glm::vec3 head{0.0f}, tail{0.0f};
};

/// The bones of `joints` (nodes of `animation`) at the rest pose: one from each joint to each child
/// joint among them; a joint with none continues its parent joint's bone for that bone's length, and
/// a lone joint is a point.
std::vector<Bone> skeleton_bones(const Animation& animation, const std::vector<int>& joints);

/// Each vertex's influences (`model` applied to `positions`): its four nearest joints, each weighted
/// 1 / max(d, 1e-6)^4 by the distance d to its nearest bone, the four summing to one.
std::vector<VertexWeights> bone_weights(const std::vector<glm::vec3>& positions, const glm::mat4& model,
                                        const std::vector<Bone>& bones);

/// A body around `bones`: one capsule of `radius` a bone (hemispheres over a tube, 12 segments), in
/// world space at the rest pose, coloured `color`, as one object named `name`; `weights` gets each
/// vertex's influence, its own bone's joint alone (a capsule is rigid on its bone; the blend is where
/// capsules overlap at a joint).
SceneObject capsule_body(const std::vector<Bone>& bones, float radius, glm::vec3 color,
                         const std::string& name, std::vector<VertexWeights>& weights);

}  // namespace gfxlab::keyframing

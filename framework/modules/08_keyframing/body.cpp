// Module 08: bones, bone weights and capsule bodies (see body.h).
#include "modules/08_keyframing/body.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "modules/08_keyframing/scene.h"
#include "scene/shapes.h"

namespace gfxlab::keyframing {

std::vector<Bone> skeleton_bones(const Animation& animation, const std::vector<int>& joints) {
  const std::vector<glm::mat4> worlds = rest_worlds(animation);
  const auto origin = [&](int node) { return glm::vec3(worlds[static_cast<std::size_t>(node)][3]); };
  const auto index_of = [&](int node) {
    const auto it = std::find(joints.begin(), joints.end(), node);
    return it == joints.end() ? -1 : static_cast<int>(it - joints.begin());
  };
  std::vector<Bone> bones;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const glm::vec3 head = origin(joints[j]);
    bool has_child = false;
    for (const int child : joints)
      if (animation.nodes[static_cast<std::size_t>(child)].parent == joints[j]) {
        bones.push_back({static_cast<int>(j), head, origin(child)});
        has_child = true;
      }
    if (has_child) continue;
    const int parent = animation.nodes[static_cast<std::size_t>(joints[j])].parent;
    const glm::vec3 tail = parent >= 0 && index_of(parent) >= 0 ? head + (head - origin(parent)) : head;
    bones.push_back({static_cast<int>(j), head, tail});
  }
  return bones;
}

std::vector<VertexWeights> bone_weights(const std::vector<glm::vec3>& positions, const glm::mat4& model,
                                        const std::vector<Bone>& bones) {
  int joints = 0;
  for (const Bone& b : bones) joints = std::max(joints, b.joint + 1);
  std::vector<VertexWeights> out;
  out.reserve(positions.size());
  std::vector<float> nearest(static_cast<std::size_t>(joints));
  for (const glm::vec3& p : positions) {
    const glm::vec3 q(model * glm::vec4(p, 1.0f));
    std::fill(nearest.begin(), nearest.end(), std::numeric_limits<float>::infinity());
    for (const Bone& b : bones) {
      const glm::vec3 along = b.tail - b.head;
      const float length2 = glm::dot(along, along);
      const float s = length2 > 0 ? std::clamp(glm::dot(q - b.head, along) / length2, 0.0f, 1.0f) : 0.0f;
      float& d = nearest[static_cast<std::size_t>(b.joint)];
      d = std::min(d, glm::length(q - (b.head + s * along)));
    }
    std::vector<std::pair<float, int>> near;  // (weight, joint)
    for (int j = 0; j < joints; ++j) {
      const float d = std::max(nearest[static_cast<std::size_t>(j)], 1e-6f);
      if (std::isfinite(d)) near.emplace_back(1.0f / (d * d * d * d), j);
    }
    std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    near.resize(std::min<std::size_t>(near.size(), 4));
    float total = 0;
    for (const auto& [w, j] : near) total += w;
    VertexWeights v;
    for (std::size_t i = 0; i < near.size(); ++i) {
      v.joints[static_cast<int>(i)] = near[i].second;
      v.weights[static_cast<int>(i)] = near[i].first / total;
    }
    out.push_back(v);
  }
  return out;
}

SceneObject capsule_body(const std::vector<Bone>& bones, float radius, glm::vec3 color,
                         const std::string& name, std::vector<VertexWeights>& weights) {
  SceneObject body;
  body.name = name;
  Mesh& mesh = body.mesh;
  const Mesh sphere = make_uv_sphere(radius, 12, 8);
  for (const Bone& bone : bones) {
    const glm::vec3 along = bone.tail - bone.head;
    const float length = glm::length(along);
    // +y onto the bone; the sphere's upper half moved up by the bone's length: a capsule.
    const glm::quat turn =
        length > 1e-6f ? glm::quat(glm::vec3(0, 1, 0), along / length) : glm::quat(1, 0, 0, 0);
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (std::size_t v = 0; v < sphere.positions.size(); ++v) {
      glm::vec3 p = sphere.positions[v];
      if (p.y > 0) p.y += length;
      mesh.positions.push_back(bone.head + turn * p);
      mesh.normals.push_back(turn * sphere.normals[v]);
      VertexWeights w;
      w.joints[0] = bone.joint;
      w.weights[0] = 1.0f;
      weights.push_back(w);
    }
    for (const std::uint32_t i : sphere.indices) mesh.indices.push_back(base + i);
  }
  body.colors.assign(mesh.positions.size(), Color(color, 1.0f));
  return body;
}

}  // namespace gfxlab::keyframing

// Module 08's CPU side of the pipeline (see keyframing_pipeline.h).
#include "modules/08_keyframing/pipeline.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "modules/software_pipeline/pipeline.h"

namespace gfxlab::keyframing {

PreparedAnimation prepare_animation(const Scene& scene, int keys_per_second) {
  PreparedAnimation out;
  out.objects = cached_scene_objects(scene);
  out.camera = scene_camera(scene);
  out.animation = parse_animation(scene, *out.objects, keys_per_second);
  if (!out.animation.objects.empty()) {  // a glTF file's meshes follow the scene's objects
    auto objects = std::make_shared<std::vector<SceneObject>>(*out.objects);
    objects->insert(objects->end(), out.animation.objects.begin(), out.animation.objects.end());
    out.objects = std::move(objects);
  }
  std::vector<bool> drawn(out.objects->size(), false);
  const std::vector<SkinnedMesh>& skins = out.animation.skins;
  const auto skin_of = [&](int node) {
    for (std::size_t s = 0; s < skins.size(); ++s)
      if (skins[s].node == node) return static_cast<int>(s);
    return -1;
  };
  for (std::size_t i = 0; i < out.animation.animation.nodes.size(); ++i) {
    const int mesh = out.animation.animation.nodes[i].mesh;
    if (mesh < 0) continue;
    out.draws.push_back({static_cast<int>(i), static_cast<std::size_t>(mesh), skin_of(static_cast<int>(i))});
    drawn[static_cast<std::size_t>(mesh)] = true;
  }
  for (std::size_t s = 0; s < skins.size(); ++s)
    if (skins[s].node < 0) {
      out.draws.push_back({-1, skins[s].object, static_cast<int>(s)});
      drawn[skins[s].object] = true;
    }
  for (std::size_t o = 0; o < drawn.size(); ++o)
    if (!drawn[o]) out.draws.push_back({-1, o});
  return out;
}

glm::mat4 clip_from_world(const Camera& camera, int width, int height, const PipelineViewport& viewport) {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  glm::mat4 adjust(1.0f);  // to_pipeline_clip as a matrix: x' = x s + w o
  adjust[0][0] = viewport.clip_scale.x;
  adjust[1][1] = viewport.clip_scale.y;
  adjust[3][0] = viewport.clip_offset.x;
  adjust[3][1] = viewport.clip_offset.y;
  return adjust * camera.view_projection(aspect);
}

glm::vec3 fixed_lighting(glm::vec3 kd, glm::vec3 normal) {
  const float len2 = glm::dot(normal, normal);
  float diffuse = 0;
  if (len2 > 1e-30f && len2 < 3.0e38f)
    diffuse = std::max(0.0f, glm::dot(normal / std::sqrt(len2), kLightDirection));
  return glm::clamp(kd * (kAmbient + (1.0f - kAmbient) * diffuse), glm::vec3(0.0f), glm::vec3(1.0f));
}

std::vector<glm::vec3> skinned_positions(const PreparedAnimation& prepared, const SkinnedMesh& mesh,
                                         const Pose& pose, const PoseDrawing& with) {
  const SceneObject& object = (*prepared.objects)[mesh.object];
  const std::vector<glm::mat4> joints = with.joint_matrices(mesh.skin, pose);  // 08.8
  std::vector<glm::vec3> out;
  out.reserve(object.mesh.positions.size());
  for (std::size_t v = 0; v < object.mesh.positions.size(); ++v) {
    const glm::mat4 m = with.skinning_matrix(joints, mesh.weights[v]);  // 08.8
    out.emplace_back(m * (object.model * glm::vec4(object.mesh.positions[v], 1.0f)));
  }
  return out;
}

void draw_pose_cpu(const PreparedAnimation& prepared, const Pose& pose, Framebuffer& framebuffer,
                   StageLog& log, const PoseDrawing& with) {
  const int width = framebuffer.width(), height = framebuffer.height();
  if (!framebuffer.depth) framebuffer.depth.emplace(width, height);
  framebuffer.depth->clear(1.0f);
  const PipelineViewport viewport = pipeline_viewport(width, height);
  const glm::mat4 to_clip = clip_from_world(prepared.camera, width, height, viewport);
  software::DrawSettings settings;
  settings.varying_count = 2;  // world normal, kd
  const software::FragmentShader shader = [](const software::Fragment& f) {
    return Color(fixed_lighting(glm::vec3(f.varyings[1]), glm::vec3(f.varyings[0])), 1.0f);
  };
  software::DrawStats stats;
  std::size_t instances = 0, skinned = 0;
  for (const DrawItem& item : prepared.draws) {
    const SceneObject& object = (*prepared.objects)[item.object];
    const bool animated = item.node >= 0 && static_cast<std::size_t>(item.node) < pose.nodes.size();
    const NodePose rest;
    const NodePose& node = animated ? pose.nodes[static_cast<std::size_t>(item.node)] : rest;
    const glm::mat3 model_normals = with.normal_matrix(object.model);  // 08.6
    const glm::mat3 normals = node.normal * model_normals;
    const bool normals_given = object.mesh.has_normals();
    std::vector<software::Vertex> vertices(object.mesh.positions.size());
    std::vector<glm::mat4> joints;
    if (item.skin >= 0)
      joints = with.joint_matrices(prepared.animation.skins[static_cast<std::size_t>(item.skin)].skin,
                                   pose);  // 08.8
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      glm::mat4 world = node.world;
      glm::mat3 normal = normals;
      if (item.skin >= 0) {  // 08.8: the vertex's blend of its joints, in place of the node's world
        world = with.skinning_matrix(
            joints, prepared.animation.skins[static_cast<std::size_t>(item.skin)].weights[v]);
        normal = with.normal_matrix(world) * model_normals;
      }
      vertices[v].clip = to_clip * (world * (object.model * glm::vec4(object.mesh.positions[v], 1.0f)));
      vertices[v].varyings[0] =
          glm::vec4(normals_given ? normal * object.mesh.normals[v] : glm::vec3(0.0f), 0);
      vertices[v].varyings[1] = node.has_color ? node.color : object.colors[v];
    }
    software::draw(vertices, object.mesh.indices, viewport, settings, shader, framebuffer, &stats);
    instances += item.node >= 0 ? 1 : 0;
    skinned += item.skin >= 0 ? 1 : 0;
  }
  log.stage("cpu keyframing: " + std::to_string(prepared.draws.size()) + " meshes drawn (" +
            std::to_string(instances) + " by nodes, " + std::to_string(skinned) +
            " skinned: joint_matrices and skinning_matrix per vertex, 08.8), fixed lighting per pixel, no "
            "culling: " +
            stats.describe());
  if (skinned == 0) log.skip("skinning (08.8): the scene has no skinned mesh");
}

}  // namespace gfxlab::keyframing

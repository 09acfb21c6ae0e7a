// Module 06's vertex stage (see texturing_pipeline.h).
#include "modules/06_texturing/pipeline.h"

#include <cmath>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>

#include "core/errors.h"

namespace gfxlab::texturing {

namespace {

const SceneTexture* material_texture(const PreparedScene& prepared, const Scene& scene,
                                     const SceneObject& object, const std::string& name, bool cube) {
  if (name.empty()) return nullptr;
  const SceneTexture* texture = prepared.textures.find(name);
  const std::string what = cube ? "environment" : "texture";
  if (!texture)
    throw InputError(scene.file + ": object \"" + object.name + "\": material " + what + " \"" + name +
                     "\" is not in the scene's textures");
  if (texture->cube != cube)
    throw InputError(scene.file + ": object \"" + object.name + "\": material " + what + " \"" + name +
                     "\" is " + (cube ? "not a cube map" : "a cube map (use it as environment)"));
  return texture;
}

bool finite(const glm::vec4& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

PreparedObject prepare_object(const SceneObject& object, const glm::mat4& view_projection,
                              const PipelineViewport& viewport, std::size_t& dropped) {
  PreparedObject out;
  out.object = &object;
  const Mesh world = transformed(object.mesh, object.model);
  const glm::mat4 model_view_projection = view_projection * object.model;
  const std::size_t n = object.mesh.positions.size();
  out.vertices.resize(n);
  out.gl_vertices.reserve(n * kGlFloatsPerVertex);
  for (std::size_t i = 0; i < n; ++i) {
    software::Vertex& v = out.vertices[i];
    const glm::vec3 p = object.mesh.positions[i];
    v.clip = to_pipeline_clip(model_view_projection * glm::vec4(p, 1.0f), viewport);
    const glm::vec2 uv = object.mesh.has_uvs() ? object.mesh.uvs[i] : glm::vec2(0);
    const glm::vec3 normal = world.has_normals() ? world.normals[i] : glm::vec3(0);
    v.varyings[kObjectPosition] = glm::vec4(p, 1.0f);
    v.varyings[kMeshUv] = glm::vec4(uv, 0.0f, 0.0f);
    v.varyings[kWorldNormal] = glm::vec4(normal, 0.0f);
    v.varyings[kVertexColor] = object.colors[i];
    const glm::vec3 w = world.positions[i];
    const Color c = object.colors[i];
    out.gl_vertices.insert(out.gl_vertices.end(),
                           {v.clip.x, v.clip.y, v.clip.z, v.clip.w, p.x, p.y, p.z, uv.x, uv.y, normal.x,
                            normal.y, normal.z, w.x, w.y, w.z, c.r, c.g, c.b, c.a});
  }
  // transformed() reverses mirrored triangles' corners; the object's own order is what GL draws.
  for (std::size_t t = 0; t + 2 < object.mesh.indices.size(); t += 3) {
    bool ok = true;
    for (int k = 0; k < 3; ++k) ok = ok && finite(out.vertices[object.mesh.indices[t + k]].clip);
    if (!ok) {
      ++dropped;
      continue;
    }
    for (int k = 0; k < 3; ++k) out.indices.push_back(object.mesh.indices[t + k]);
  }
  return out;
}

}  // namespace

PreparedScene prepare_texturing(const Scene& scene, int width, int height, StageLog& log) {
  if (scene.needs().lights)  // what the file holds that the module does not use: said, not dropped
    log.warn(scene.file +
             ": lights: the scene's light(s) ignored: module 06 draws textures unlit (module 05 "
             "lights a scene)");
  PreparedScene out;
  out.viewport = pipeline_viewport(width, height);
  const Camera camera = scene_camera(scene);
  out.eye = camera.eye;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const glm::mat4 view_projection = camera.view_projection(aspect);
  out.view_projection = camera.exact_view_projection(static_cast<double>(aspect));
  out.scene_objects = cached_scene_objects(scene);
  out.textures = scene_textures(scene);
  // A mesh file material's base colour texture (an OBJ's map_Kd, a glTF's baseColorTexture): a 2D texture
  // named by its file, read once (stb_image: PNG, TGA, JPEG).
  for (const SceneObject& object : *out.scene_objects) {
    const std::string file = object.material.texture_file.string();
    if (object.material.texture.empty() && !file.empty() && !out.textures.find(file)) {
      SceneTexture texture;
      texture.name = file;
      std::error_code ec;
      if (!object.material.texture_bytes &&
          !std::filesystem::is_regular_file(object.material.texture_file, ec))
        throw InputError(file + ": no such file (the base colour texture of material " +
                         object.file_material + ")");
      texture.image = object.material.texture_bytes ? decode_image(*object.material.texture_bytes, file)
                                                    : read_png(object.material.texture_file);
      out.textures.entries.push_back(std::move(texture));
      log.state("texture " + file + ": the base colour texture (map_Kd) of material " + object.file_material);
    }
  }
  for (const SceneObject& object : *out.scene_objects) {
    PreparedObject prepared = prepare_object(object, view_projection, out.viewport, out.dropped);
    const std::string& texture =
        object.material.texture.empty() ? object.material.texture_file.string() : object.material.texture;
    prepared.texture = material_texture(out, scene, object, texture, false);
    prepared.environment = material_texture(out, scene, object, object.material.environment, true);
    out.objects.push_back(std::move(prepared));
  }
  if (out.dropped > 0)
    log.warn(scene.file + ": " + std::to_string(out.dropped) +
             " triangles skipped: a vertex is not a finite number after the vertex stage");
  return out;
}

}  // namespace gfxlab::texturing

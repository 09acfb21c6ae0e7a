#pragma once
// Module 06's framework side of the pipeline, shared by its CPU and GL versions, its ground truth and
// its tests: the scene's objects through the vertex stage (clip positions for the pipeline viewport,
// as modules 03-05), each with its texture and environment from the scene's `textures`.

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>

#include "core/stage_log.h"
#include "geometry/pipeline.h"
#include "modules/06_texturing/scene.h"
#include "modules/software_pipeline/pipeline.h"
#include "scene/objects.h"

namespace gfxlab::texturing {

/// The varyings the CPU version's vertices carry (software::Vertex::varyings).
enum VaryingSlot { kObjectPosition = 0, kMeshUv = 1, kWorldNormal = 2, kVertexColor = 3 };

/// The floats of one GL vertex: clip (4), object position (3), uv (2), world normal (3), world
/// position (3), colour (4): the attributes at locations 0-5 (texturing.h).
inline constexpr int kGlFloatsPerVertex = 19;

/// One object ready to draw.
struct PreparedObject {
  const SceneObject* object = nullptr;
  std::vector<software::Vertex> vertices;     ///< clip position and the varyings above
  std::vector<float> gl_vertices;             ///< the same vertices for the GL buffer
  std::vector<std::uint32_t> indices;         ///< triangles whose corners are all finite
  const SceneTexture* texture = nullptr;      ///< material.texture, or null
  const SceneTexture* environment = nullptr;  ///< material.environment (a cube map), or null
};

/// A scene ready to draw at one image size.
struct PreparedScene {
  PipelineViewport viewport;
  glm::vec3 eye{0};
  glm::dmat4 view_projection{1.0};  ///< world -> clip (framebuffer viewport), double: the ground truth's
  std::shared_ptr<const std::vector<SceneObject>> scene_objects;
  SceneTextures textures;
  std::vector<PreparedObject> objects;
  std::size_t dropped = 0;  ///< triangles with a non-finite corner
};

/// Runs the vertex stage for a width x height image. Throws InputError for a material naming a texture
/// the scene does not have (or a 2D texture as environment, a cube map as texture).
PreparedScene prepare_texturing(const Scene& scene, int width, int height, StageLog& log);

}  // namespace gfxlab::texturing

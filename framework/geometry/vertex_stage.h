#pragma once
// The vertex stage both versions share: scene geometry to clip space for the pipeline viewport
// (geometry/pipeline.h). The CPU computes it once; the GL version uploads the same clip-space
// positions and its vertex shader passes them through, so both rasterize the very same numbers.

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

#include "geometry/pipeline.h"
#include "scene/objects.h"
#include "scene/scene.h"

namespace gfxlab {

/// Indexed clip-space geometry: three indices a triangle.
struct ClipMesh {
  std::vector<ClipVertex> vertices;
  std::vector<std::uint32_t> indices;
  /// The number of triangles.
  std::size_t triangle_count() const { return indices.size() / 3; }
};

/// The objects' vertices through model, view and projection (`view_projection` * model, in float),
/// then re-expressed for `viewport` (to_pipeline_clip). Colours come from the object, uvs from its mesh.
ClipMesh vertex_stage(const std::vector<SceneObject>& objects, const glm::mat4& view_projection,
                      const PipelineViewport& viewport);

/// A 2D scene's triangles (window coordinates) as clip-space geometry for `viewport`: corners snapped
/// to the 1/256-pixel grid, z_ndc = 0, w = 1 (exact, so both versions see the snapped corners).
ClipMesh window_triangles(const std::vector<Triangle2D>& triangles, const PipelineViewport& viewport);

}  // namespace gfxlab

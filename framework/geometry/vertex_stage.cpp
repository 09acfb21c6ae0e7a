#include "geometry/vertex_stage.h"

#include "geometry/fixed_point.h"

namespace gfxlab {

ClipMesh vertex_stage(const std::vector<SceneObject>& objects, const glm::mat4& view_projection,
                      const PipelineViewport& viewport) {
  ClipMesh out;
  for (const SceneObject& object : objects) {
    const glm::mat4 model_view_projection = view_projection * object.model;
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (std::size_t i = 0; i < object.mesh.positions.size(); ++i) {
      ClipVertex v;
      v.position =
          to_pipeline_clip(model_view_projection * glm::vec4(object.mesh.positions[i], 1.0f), viewport);
      v.color = object.colors[i];
      if (object.mesh.has_uvs()) v.uv = object.mesh.uvs[i];
      out.vertices.push_back(v);
    }
    for (std::uint32_t index : object.mesh.indices) out.indices.push_back(base + index);
  }
  return out;
}

ClipMesh window_triangles(const std::vector<Triangle2D>& triangles, const PipelineViewport& viewport) {
  ClipMesh out;
  for (const Triangle2D& triangle : triangles) {
    for (const Vertex2D& corner : triangle.corners) {
      ClipVertex v;
      const glm::vec2 snapped(snap_to_subpixel_grid(corner.position.x),
                              snap_to_subpixel_grid(corner.position.y));
      v.position = window_to_pipeline_clip(snapped, 0.0f, viewport);
      v.color = corner.color;
      out.indices.push_back(static_cast<std::uint32_t>(out.vertices.size()));
      out.vertices.push_back(v);
    }
  }
  return out;
}

}  // namespace gfxlab

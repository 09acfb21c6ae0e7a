#pragma once
// Module 09's GL host code: the flattened BVH, the triangles, their normals and the materials in
// buffer textures (the layout of contracts/ray_tracing.h), the scene's uniforms, and one triangle
// over the viewport for the student's ray_tracing.frag.

#include <memory>
#include <string>

#include "contracts/ray_tracing.h"
#include "core/stage_log.h"
#include "image/image.h"
#include "module_api/gl_session.h"
#include "modules/09_ray_tracing/pipeline.h"
#include "modules/09_ray_tracing/scene.h"

namespace gfxlab::ray_tracing {

/// What the GL version traverses: the student's SAH BVH (09.3) for bvh_* and kdtree_sah (GLSL
/// traverses BVHs only), or one leaf of every triangle for none and for small scenes.
struct GlTraceInput {
  std::shared_ptr<const Accelerator> accel;  ///< the BVH (cached_accelerator), or null for one leaf
  Bvh leaf;
  const Bvh& bvh() const { return accel ? accel->bvh : leaf; }
};

/// The BVH the GL version uploads for `setup`, logged.
GlTraceInput gl_trace_input(const std::shared_ptr<const TracedScene>& scene, const RayTracingSetup& setup,
                            StageLog& log);

/// Draws the scene with the student's shader into the bound target of width x height
/// (`nodes_view`: the heat-map variant, NODES_VIEW 1). Logs what ran.
void draw_gl(const TracedScene& scene, const GlTraceInput& input, const RayTracingSetup& setup, int width,
             int height, bool nodes_view, GlSession& gl, const std::string& module_folder, StageLog& log);

/// The GL version's boxes tested per pixel (the shader's NODES_VIEW pass into a target of its own),
/// as nodes_picture draws them.
Image gl_nodes_picture(const TracedScene& scene, const GlTraceInput& input, const RayTracingSetup& setup,
                       int width, int height, GlSession& gl, const std::string& module_folder);

}  // namespace gfxlab::ray_tracing

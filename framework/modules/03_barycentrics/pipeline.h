#pragma once
// Module 03's framework side of the pipeline, shared by its CPU and GL versions, its ground truth and
// its tests:
//
//   3D objects --vertex_stage (camera, aspect W / H, pipeline viewport)--> clip space
//   2D triangles --window_triangles--> clip space (w = 1)
//     --drop triangles with a non-finite corner (a warning names the scene, the object, the triangle)-->
//     clip-space triangles (what the GL version uploads: GL clips itself)
//     --clip as GL (Mesa's draw module) does, with a ClipFunction (the student's 03.4 clip_polygon for
//       renders): against the planes some corner is outside of, in Mesa's order: the pipeline
//       viewport's sides x <= w, x >= -w, y <= w, y >= -w (far outside the framebuffer; they keep
//       window coordinates of corners near w = 0 bounded), then near (0, 0, 1, 1) and far (0, 0, -1, 1);
//       a triangle wholly outside one plane is dropped-->
//     --screen-space mode only: attributes of the clipper's new corners as GL's noperspective rule
//       gives them (see noperspective_corners)-->
//     --fan, to_window--> window triangles, each remembering its scene triangle (`source`)
//
// The ground truth works on the same scene in double precision and never calls student code.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "contracts/barycentrics.h"
#include "core/enum_names.h"
#include "core/stage_log.h"
#include "geometry/pipeline.h"
#include "scene/scene.h"

namespace gfxlab::barycentrics {

/// GL's near plane, z >= -w, and far plane, z <= w, in clip space.
inline constexpr glm::vec4 kNearPlane{0, 0, 1, 1};
inline constexpr glm::vec4 kFarPlane{0, 0, -1, 1};

/// A clipping function of the 03.4 contract (clip_polygon).
using ClipFunction = ClipPolygon (*)(const ClipPolygon&, glm::vec4);

/// The interpolation modes' names, the `interpolation` parameter's choices in order (03's and 06's).
inline constexpr EnumName<Interpolation> kInterpolationNames[] = {{Interpolation::Perspective, "perspective"},
                                                                  {Interpolation::ScreenSpace, "screen"}};
static_assert(one_to_one(kInterpolationNames));

/// "perspective" or "screen" (kInterpolationNames; the module's `interpolation` parameter); throws
/// UsageError otherwise.
Interpolation interpolation_from_name(const std::string& name);

/// The scene's triangles in clip space for the pipeline viewport, unclipped.
struct ClipScene {
  PipelineViewport viewport;
  std::vector<ClipVertex> vertices;  ///< three per finite triangle, in scene order (GL draws these)
  std::vector<glm::dvec4> exact;     ///< the same positions computed in double precision (ground truth)
  std::vector<std::size_t> source;   ///< each triangle's number in the scene
  std::size_t dropped = 0;           ///< triangles dropped for a non-finite corner
  std::size_t triangle_count() const { return vertices.size() / 3; }
};

/// The scene's 3D objects (camera, aspect width / height) or, without objects, its 2D triangles, for
/// a width x height image; triangles with a non-finite corner are dropped with a warning in `log`
/// naming the scene file, the object and the triangle (the first few, then a count).
/// `max_viewport` is GL_MAX_VIEWPORT_DIMS.
ClipScene clip_scene(const Scene& scene, int width, int height, StageLog& log, int max_viewport = 16384);

/// Clip-space triangles given directly (tests): every three vertices a triangle, named in warnings
/// as `<name> triangle <i>`; `exact` is filled from the float positions.
ClipScene clip_scene(const std::vector<ClipVertex>& vertices, const PipelineViewport& viewport,
                     const std::string& name, StageLog& log);

/// GL's noperspective rule for the corners a clipper added: a new corner on edge (a, b) of `before`
/// gets the attribute at the fraction of the way from a to b measured in the window (after the divide
/// by w), not in clip space, as Mesa's draw_pipe_clip computes it. Rewrites the colour and uv of
/// every corner of `after` that is not a corner of `before`.
void noperspective_corners(const ClipPolygon& before, glm::vec4 plane, ClipPolygon& after);

/// One clip-space triangle through clipping (`clip`; the planes above), the screen-space
/// attribute rule when `mode` asks for it, the fan and to_window. Appends to `out`.
void window_triangles(const std::array<ClipVertex, 3>& triangle, std::size_t source,
                      const PipelineViewport& viewport, Interpolation mode, ClipFunction clip,
                      std::vector<WindowTriangle>& out);

/// Every triangle of `scene` through window_triangles.
std::vector<WindowTriangle> window_triangles(const ClipScene& scene, Interpolation mode, ClipFunction clip);

}  // namespace gfxlab::barycentrics

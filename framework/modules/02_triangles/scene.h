#pragma once
// Module 02's framework side of the scene: the triangles both versions draw, exactly the same
// numbers for the CPU and for GL, and the framework's own ground truth. Not the student's code.
//
// From the scene to what is rasterized:
//  1. a triangle with a non-finite corner or colour is dropped with a warning that names it;
//  2. a triangle reaching beyond the guard band (geometry/clip.h) is clipped to it in double
//     precision (Sutherland–Hodgman) and fan-triangulated, its new corners snapped to the 1/256 grid,
//     so no 64-bit edge product can overflow; a triangle inside the band is left exactly as it is;
//  3. corners go to clip space for the pipeline viewport (window_triangles), and back to window
//     coordinates and fixed point in llvmpipe's float order (to_window, to_fixed) for the CPU.

#include <cstddef>
#include <vector>

#include "contracts/triangles.h"
#include "core/stage_log.h"
#include "geometry/clip.h"
#include "geometry/pipeline.h"
#include "geometry/vertex_stage.h"
#include "scene/scene.h"

namespace gfxlab::triangles {

/// The triangles of one request as both versions draw them.
struct PreparedTriangles {
  PipelineViewport viewport;        ///< the pipeline viewport of the width x height framebuffer
  ClipMesh mesh;                    ///< three vertices per triangle, clip space for `viewport`
  std::vector<std::size_t> source;  ///< per triangle: its index in scene.triangles
  std::size_t dropped = 0;          ///< triangles dropped for non-finite numbers
  std::size_t clipped = 0;          ///< scene triangles cut to the guard band
};

/// Steps 1-3 above for a width x height framebuffer; warnings go to `log`, naming `scene_file`.
PreparedTriangles prepare_triangles(const std::vector<Triangle2D>& triangles, const std::string& scene_file,
                                    int width, int height, StageLog& log);

/// The part of `triangle` inside `band`, fan-triangulated, corners snapped to the 1/256 grid and all
/// coloured with the triangle's last corner (its flat colour). Empty when it misses the band. A cut
/// point depends only on the edge, not on its direction, so neighbours that share an edge share its cut.
std::vector<Triangle2D> clip_to_band(const Triangle2D& triangle, const Rect& band);

/// Triangle t of `mesh` in fixed point, as the CPU rasterizes it (to_window, then to_fixed).
FixedTriangle fixed_triangle(const ClipMesh& mesh, std::size_t t, const PipelineViewport& viewport);

}  // namespace gfxlab::triangles

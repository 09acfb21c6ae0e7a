#pragma once
// The vertex data that flows between the pipeline's stages, and the one viewport transform both
// versions use, so the CPU sees exactly the window coordinates llvmpipe computes.
//
//   object space --model--> world --view--> eye --projection--> clip space   (framework: vertex_stage)
//   clip space --clip against near/far (module 03/04, the student's clip_polygon)-->
//   clip space --divide by w, viewport (to_window)--> window coordinates --rasterize (modules 02-04)
//
// The pipeline viewport. llvmpipe clips triangles that cross the edges of the GL viewport in clip
// space; the new vertices carry float rounding errors that would move edges by 1/256 pixel against
// the CPU's unclipped triangle. So both versions use a GL viewport reaching well past the
// framebuffer (it covers the guard band, geometry/clip.h) whose size is a power of two (then the
// viewport scale is exact), and clip coordinates are re-expressed for that viewport on the CPU
// before either version sees them (to_pipeline_clip). The framebuffer itself still limits what is drawn.

#include <array>
#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "image/image.h"

namespace gfxlab {

/// A vertex in homogeneous clip space with its attributes.
struct ClipVertex {
  glm::vec4 position{0, 0, 0, 1};  ///< clip coordinates (x, y, z, w), for the pipeline viewport
  Color color{1, 1, 1, 1};         ///< linear RGBA
  glm::vec2 uv{0, 0};              ///< texture coordinate
};

/// A convex polygon in clip space (a triangle before clipping; up to 3 + planes corners after).
using ClipPolygon = std::vector<ClipVertex>;

/// A vertex after the perspective divide and the viewport transform.
struct WindowVertex {
  glm::vec3 position{0, 0, 0};  ///< window x, y (pixels, bottom-left origin) and depth z
  float inv_w = 1;              ///< 1 / clip w (> 0 after near-plane clipping), for perspective correction
  Color color{1, 1, 1, 1};
  glm::vec2 uv{0, 0};
};

/// A triangle in window coordinates, corners in the order they were given (either winding).
struct WindowTriangle {
  std::array<WindowVertex, 3> corners;
  std::size_t source = 0;  ///< the scene triangle it came from (for messages)
};

/// How clip-space depth maps to window depth: GL's default [-1, 1] -> [0, 1], or [0, 1] -> [0, 1]
/// (glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE), used for reversed Z).
enum class DepthRange { MinusOneToOne, ZeroToOne };

/// The GL viewport both versions map clip space with (see the file comment).
struct PipelineViewport {
  int x = 0, y = 0;           ///< GL viewport origin (negative: left of / below the framebuffer)
  int width = 0, height = 0;  ///< GL viewport size, powers of two
  glm::vec3 scale{0};         ///< llvmpipe's viewport scale: (width / 2, height / 2, depth scale)
  glm::vec3 translate{0};   ///< llvmpipe's viewport translate: (x + width / 2, y + height / 2, depth offset)
  glm::vec2 clip_scale{1};  ///< framebuffer clip space -> pipeline clip space: x' = x * s + w * o
  glm::vec2 clip_offset{0};
};

/// The pipeline viewport for a width x height framebuffer: powers of two of at least 4 width and
/// 4 height, starting a quarter of their size left of and below the framebuffer, capped at
/// `max_size` (GL_MAX_VIEWPORT_DIMS). `range` picks the depth mapping.
PipelineViewport pipeline_viewport(int width, int height, DepthRange range = DepthRange::MinusOneToOne,
                                   int max_size = 16384);

/// Re-expresses a clip-space position made for glViewport(0, 0, width, height) for the pipeline
/// viewport: the same window position after the divide, up to float rounding (z and w unchanged).
glm::vec4 to_pipeline_clip(glm::vec4 clip, const PipelineViewport& viewport);

/// The clip-space position of window position (x, y) (pixels) at depth z_ndc with w = 1, for the
/// pipeline viewport. Exact for positions on the 1/256-pixel grid (2D scenes).
glm::vec4 window_to_pipeline_clip(glm::vec2 window, float z_ndc, const PipelineViewport& viewport);

/// The perspective divide and viewport transform in llvmpipe's float order:
/// inv_w = 1 / w; x_window = (x * inv_w) * scale.x + translate.x (likewise y, z). Attributes copied.
/// `v.position.w` must be non-zero (clip against the near plane first).
WindowVertex to_window(const ClipVertex& v, const PipelineViewport& viewport);

/// True when every coordinate of the position and every attribute is a finite number.
bool is_finite(const ClipVertex& v);

}  // namespace gfxlab

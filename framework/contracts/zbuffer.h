#pragma once
// Module 04 — The z-buffer. The student's contract: the functions declared here are the ones you
// write, in assignments/04_zbuffer/. Do not change this file.
//
// Builds on modules 02 and 03: coverage from 02's setup_triangle, colours and depth from 03's
// barycentric coordinates.
//
// Conventions:
//  - Window depth z is in [0, 1]. With GL's default mapping the near plane is at 0 and the far plane
//    at 1, and nearer wins with DepthCompare::Less. With reversed Z (DepthFormat::ReversedFloat32,
//    clip control zero-to-one and a projection that maps the near plane to 1) the far plane is at 0
//    and nearer wins with DepthCompare::Greater.
//  - Depth is interpolated linearly in window coordinates (screen-space barycentrics, no perspective
//    correction): z / w is what varies linearly across the screen, and window z already is z / w.
//  - The depth buffer holds every value as a float, but only values its format can store: quantize
//    first (quantize_depth), compare the quantized value, store the quantized value.
//  - Colours are perspective-correct (03.3).

#include <cstddef>
#include <vector>

#include "geometry/pipeline.h"
#include "image/image.h"

namespace gfxlab::zbuffer {

/// The depth test's comparison, as glDepthFunc's: the incoming fragment passes when
/// `incoming <op> stored` holds.
enum class DepthCompare { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

/// What the depth stage does.
struct DepthState {
  DepthFormat format = DepthFormat::Unorm24;
  DepthCompare compare = DepthCompare::Less;
  bool write = true;  ///< store passing fragments' depth (glDepthMask)
};

/// 04.4 — The value a depth buffer of `format` stores for window depth z: for the fixed-point
/// formats with n bits (16, 24), clamp z to [0, 1] and round to the nearest of the 2^n - 1 steps,
/// round(z (2^n - 1)) / (2^n - 1); for the float formats z itself (a float already), clamped to [0, 1].
/// NaN is stored as the far value of the format.
float quantize_depth(float z, DepthFormat format);

/// 04.1 — The depth test: true when `incoming` passes against `stored` under `compare`.
bool depth_test(float incoming, float stored, DepthCompare compare);

/// 04.2 — The depth a cleared buffer holds: the far plane, 1 for the standard formats and 0 for
/// reversed Z.
float clear_depth_value(DepthFormat format);

/// 04.2 — Clears every pixel of `depth` to clear_depth_value(format).
void clear_depth(DepthBuffer& depth, DepthFormat format);

/// 04.1 — Draws one window-space triangle (either winding) with the depth test: at each covered
/// pixel centre (02's coverage), interpolate depth in screen space (03.1), quantize it (04.4), test it
/// against the buffer (04.1); when it passes, write the perspective-correct colour (03.3) and, when
/// state.write, the quantized depth. `depth` and `framebuffer` have the same size.
void draw_triangle(const WindowTriangle& triangle, const DepthState& state, Framebuffer& framebuffer,
                   DepthBuffer& depth);

/// 04.3 — The painter's algorithm's drawing order: the triangles' indices sorted back to front by
/// the mean window depth of their corners (farthest first; for reversed Z the farthest has the
/// smallest depth, so pass `reversed` = true). Ties keep the input order (a stable sort).
std::vector<std::size_t> painters_order(const std::vector<WindowTriangle>& triangles, bool reversed);

/// 04.5 — The GL version's depth state: enable the depth test, set the comparison (glDepthFunc) and
/// the write mask (glDepthMask), set the clear depth to the format's far value (glClearDepth) and clear
/// the depth buffer, and for reversed Z switch to zero-to-one clip space with
/// glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) (otherwise GL_NEGATIVE_ONE_TO_ONE). The framework has
/// made the depth attachment in the format's GL internal format.
void set_depth_state_gl(const DepthState& state);

}  // namespace gfxlab::zbuffer

#pragma once
// Module 04's ground truth: the truly visible surface at every pixel centre, computed by the
// framework in double precision (never by student code), and the pixels where two surfaces are so
// close in depth that a depth format cannot be expected to order them (ties).
//
// Coverage is the render's own (the same clipped window triangles, corners snapped to 1/256 pixel,
// the same tie rule), so the truth differs from a render only in which surface is in front. The
// true depth of a scene triangle at a pixel centre comes from its plane in homogeneous clip space,
// in double: the 4D vector N with N . V_i = 0 for its three clip-space corners (positions through
// the model, view and projection matrices in double) gives z_ndc = -(N_x x + N_y y + N_w) / N_z at
// NDC (x, y), exact for every triangle not seen edge-on, whatever was clipped. Nearer is smaller
// z_ndc (larger for reversed Z); of equal depths the first drawn wins (as with DepthCompare::Less).
//
// The tie rule. At a pixel take the two front-most surfaces (by true depth), a and b, and the depths
// each rasterizer interpolates for them: the CPU's z (screen-space weights from the corners snapped
// to 1/256 pixel, as 03.1 computes them) and GL's z' (llvmpipe sets up its depth plane from the
// unsnapped float corners). They tie when
//     |z_a - z_b| < r   or   |z'_a - z'_b| < r   or   the two differences have opposite signs,
// with r = step(format, max(z_a, z_b)) + e_a + e_b, where step is the format's resolution there
// (1 / (2^n - 1) for n-bit fixed point; the spacing of floats at z for the float formats) and e
// bounds one triangle's float rounding in GL's plane evaluation over a W x H framebuffer:
//     e = 2^-23 (max_i |z_i| + |dz/dx| W + |dz/dy| H).
// Outside ties both orders are decided by more than the format can round away, and agree, so the
// CPU and GL z-buffers must show the same surface.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "image/image.h"
#include "modules/04_zbuffer/pipeline.h"
#include "scene/scene.h"

namespace gfxlab::zbuffer {

/// A reference Sutherland–Hodgman clip with the 03.4 contract, for framework code that must not
/// depend on the student's (ground truth, tests).
ClipPolygon reference_clip_polygon(const ClipPolygon& polygon, glm::vec4 plane);

/// The truly visible surface of a scene at one image size and depth setup.
struct TrueVisibility {
  int width = 0, height = 0;
  Image color;  ///< the front surface's colour (perspective-correct), background elsewhere
  std::vector<std::int64_t>
      front;  ///< per pixel (row by row from the bottom) the scene triangle in front, or -1
  std::vector<std::uint8_t> tie;  ///< per pixel 1 when the front two surfaces tie (see above)
  /// per pixel |z - z'| + e of the front surface: how far the CPU's depth may lie from GL's before
  /// either stores it (the snapped against the unsnapped plane, and GL's float rounding)
  std::vector<double> deviation;
  std::size_t covered = 0;  ///< pixels with a surface
  std::size_t ties = 0;     ///< pixels that tie
};

/// Computes the true visibility (see the file comment). Throws InputError as the scene's parsing does.
TrueVisibility true_visibility(const Scene& scene, int width, int height, const DepthSetup& setup);

/// The resolution of `format` at window depth z (see the file comment).
double depth_step(DepthFormat format, double z);

/// A pixel of a render is wrong when some RGB channel differs from the truth's by more than this
/// many 8-bit steps (interpolation differences stay within 1; another surface's colour differs by more).
inline constexpr int kWrongPixelSteps = 3;

/// The number of wrong pixels of `image` against `truth.color`.
std::size_t wrong_pixels(const TrueVisibility& truth, const Image& image);

/// How a CPU and a GL render of the same request agree, pixel by pixel.
struct Agreement {
  std::size_t differing = 0;            ///< pixels differing by more than `tolerance` steps in some channel
  std::size_t differing_at_ties = 0;    ///< of those, pixels that tie (allowed)
  std::size_t differing_elsewhere = 0;  ///< the rest (must be 0)
  std::size_t ties = 0;                 ///< all pixels that tie
};

/// Compares `cpu` with `gl` under `truth`'s tie rule.
Agreement cpu_gl_agreement(const TrueVisibility& truth, const Image& cpu, const Image& gl, int tolerance = 1);

}  // namespace gfxlab::zbuffer

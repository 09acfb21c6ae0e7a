#pragma once
// Module 06's ground truth, computed by the framework alone (no student code).
//
// The truth: at 8 x 8 stratified samples per pixel, a ray in double from the eye through the sample,
// the nearest scene triangle it hits (exact world-space barycentrics, so perspective is exact), the
// uv there (the mesh's, or the framework's own copy of 06.1's projection of the object position, the
// atlas cell, uv_scale), and the texture as the piecewise-constant function its texels are (the
// texel containing uv, wrapped as the parameters say), times the vertex colour; the 64 samples are
// box-filtered into the pixel. Background where nothing is hit.

#include <optional>

#include "image/image.h"
#include "modules/06_texturing/scene.h"
#include "scene/scene.h"

namespace gfxlab::texturing {

/// The most triangles the truth ray-casts (beyond it: no truth).
inline constexpr std::size_t kTruthMaxTriangles = 64;

/// The truth above for a width x height image; nothing for scenes with more than kTruthMaxTriangles
/// triangles or with an environment map.
std::optional<Image> true_texture_image(const Scene& scene, int width, int height,
                                        const TexturingSetup& setup);

/// The framework's own nearest texel lookup (the truth's texture function), independent of 06.3.
Color reference_nearest(const Image& texture, double u, double v, WrapMode wrap);

}  // namespace gfxlab::texturing

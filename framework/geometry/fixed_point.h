#pragma once
// Fixed-point window coordinates, as GL rasterizers (and Mesa's llvmpipe) snap vertices before
// rasterizing: 8 sub-pixel bits, so one unit is 1/256 of a pixel and every edge test is exact
// integer arithmetic.
//
// The fixed-point origin is the centre of pixel (0, 0): pixel (i, j) has its centre at
// (256 i, 256 j). A window position (x, y) (pixels, bottom-left origin) maps to
// (round(256 (x - 0.5)), round(256 (y - 0.5))), rounding to nearest with ties to even, in single
// precision, exactly as llvmpipe's triangle setup computes it (SSE cvtps2dq).

#include <cstdint>

#include <glm/vec2.hpp>

namespace gfxlab {

/// GL's sub-pixel precision: 8 bits.
inline constexpr int kSubpixelBits = 8;
/// One pixel in fixed point: 256 units.
inline constexpr std::int64_t kFixedOne = std::int64_t{1} << kSubpixelBits;

/// A point in fixed-point window coordinates (units of 1/256 pixel, origin at pixel (0, 0)'s centre).
struct FixedPoint {
  std::int64_t x = 0;
  std::int64_t y = 0;
};

/// Snaps a window position (pixels, bottom-left origin) to fixed point as llvmpipe does (see above).
/// The position must be finite and within about ±2^30 pixels (the framework clips to its guard band first).
FixedPoint to_fixed(glm::vec2 window);

/// The window position of a fixed-point point (the inverse of to_fixed on the 1/256 grid).
glm::dvec2 to_window(FixedPoint p);

/// The fixed-point position of pixel (x, y)'s centre: (256 x, 256 y).
inline FixedPoint pixel_centre(int x, int y) {
  return {std::int64_t{x} * kFixedOne, std::int64_t{y} * kFixedOne};
}

/// Snaps a window coordinate to the 1/256-pixel grid (ties to even). Scenes given in window
/// coordinates are snapped with it before either version sees them, so both draw exactly the same shape.
float snap_to_subpixel_grid(float v);

}  // namespace gfxlab

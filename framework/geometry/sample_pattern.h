#pragma once
// Where a pixel's samples lie for supersampling, the same positions in the CPU and GL versions.

#include <vector>

#include "geometry/fixed_point.h"

namespace gfxlab {

/// The sample positions of one pixel, in fixed-point units relative to the pixel's centre
/// (so the centre itself is (0, 0) and the pixel spans [-128, 128) on each axis).
struct SamplePattern {
  std::vector<FixedPoint> offsets;
  /// The number of samples per pixel.
  int count() const { return static_cast<int>(offsets.size()); }
};

/// The pattern for `samples` samples per pixel: 1 (the centre), 4 (llvmpipe's 4x MSAA pattern:
/// (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875) from the pixel's bottom-left
/// corner) or 16 (the 4x pattern at half size in each quarter of the pixel: what GL draws when a
/// target of twice the size with 4x MSAA is box-filtered down by 2x2, llvmpipe having no 16x MSAA).
/// Throws InputError for any other count.
SamplePattern sample_pattern(int samples);

}  // namespace gfxlab

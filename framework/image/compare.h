#pragma once
// Comparing two images: the error metrics every comparison in gfxlab reports, and a heat map.

#include "image/image.h"

namespace gfxlab {

/// Error between two images of the same size, measured on the 8-bit values (what a PNG holds).
struct ImageDiff {
  int max_abs[4] = {0, 0, 0, 0};      ///< largest absolute difference per channel, in 8-bit steps
  double mean_abs[4] = {0, 0, 0, 0};  ///< mean absolute difference per channel, in 8-bit steps
  std::size_t differing_pixels = 0;   ///< pixels where some channel differs by more than the tolerance
  double psnr = 0;                    ///< peak signal-to-noise ratio over RGB in dB; +inf when equal
  int max_abs_any() const;            ///< the largest of max_abs
  double mean_abs_rgb() const;        ///< mean of mean_abs over R, G, B
};

/// Compares `a` and `b` (same size, else InputError). `tolerance` is in 8-bit steps: a pixel counts as
/// differing when some channel differs by more than it.
ImageDiff compare_images(const Image& a, const Image& b, int tolerance = 0);

/// A heat map of |a - b|: black where equal, then blue → red → yellow → white as the largest channel
/// difference grows to `full_scale` steps (default 32) and beyond.
Image difference_heat_map(const Image& a, const Image& b, int full_scale = 32);

/// True when some pixel has a NaN or infinite channel.
bool has_non_finite(const Image& image);

}  // namespace gfxlab

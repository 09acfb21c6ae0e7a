#include "image/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace gfxlab {

namespace {

void require_same_size(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) {
    throw InputError("cannot compare a " + std::to_string(a.width()) + "x" + std::to_string(a.height()) +
                     " image with a " + std::to_string(b.width()) + "x" + std::to_string(b.height()) +
                     " one");
  }
}

int channel_difference(const Color& a, const Color& b, int k) {
  return std::abs(static_cast<int>(quantize_channel(a[k])) - static_cast<int>(quantize_channel(b[k])));
}

/// The heat-map ramp: 0 → black, then blue, red, yellow, white at 1.
Color heat(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  if (t <= 0.0f) return Color(0, 0, 0, 1);
  const Color stops[] = {Color(0, 0, 0.5f, 1), Color(0, 0, 1, 1), Color(1, 0, 0, 1), Color(1, 1, 0, 1),
                         Color(1, 1, 1, 1)};
  const float s = t * 4.0f;
  const int i = std::min(3, static_cast<int>(s));
  return stops[i] + (stops[i + 1] - stops[i]) * (s - static_cast<float>(i));
}

}  // namespace

int ImageDiff::max_abs_any() const {
  return *std::max_element(max_abs, max_abs + 4);
}

double ImageDiff::mean_abs_rgb() const {
  return (mean_abs[0] + mean_abs[1] + mean_abs[2]) / 3.0;
}

ImageDiff compare_images(const Image& a, const Image& b, int tolerance) {
  require_same_size(a, b);
  ImageDiff diff;
  double sum[4] = {0, 0, 0, 0};
  double squared_rgb = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      int largest = 0;
      for (int k = 0; k < 4; ++k) {
        const int d = channel_difference(a.at(x, y), b.at(x, y), k);
        diff.max_abs[k] = std::max(diff.max_abs[k], d);
        sum[k] += d;
        if (k < 3) squared_rgb += static_cast<double>(d) * d;
        largest = std::max(largest, d);
      }
      if (largest > tolerance) ++diff.differing_pixels;
    }
  }
  const double n = static_cast<double>(a.width()) * a.height();
  for (int k = 0; k < 4; ++k) diff.mean_abs[k] = sum[k] / n;
  const double mse = squared_rgb / (3.0 * n);
  diff.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  return diff;
}

Image difference_heat_map(const Image& a, const Image& b, int full_scale) {
  require_same_size(a, b);
  Image map(a.width(), a.height());
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      int largest = 0;
      for (int k = 0; k < 4; ++k) largest = std::max(largest, channel_difference(a.at(x, y), b.at(x, y), k));
      map.at(x, y) = heat(static_cast<float>(largest) / static_cast<float>(std::max(1, full_scale)));
    }
  }
  return map;
}

bool has_non_finite(const Image& image) {
  for (const Color& c : image.pixels())
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(c[k])) return true;
  return false;
}

}  // namespace gfxlab

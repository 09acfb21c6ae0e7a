#include "module_api/buffers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace gfxlab {

namespace {

/// The ramp's stops, evenly spaced from t = 0 to t = 1 (close to matplotlib's viridis).
constexpr std::array<std::array<float, 3>, 5> kRamp = {{{0.267f, 0.005f, 0.329f},
                                                        {0.230f, 0.322f, 0.546f},
                                                        {0.128f, 0.567f, 0.551f},
                                                        {0.369f, 0.789f, 0.383f},
                                                        {0.993f, 0.906f, 0.144f}}};

/// Eye-space distance of stored depth `d` (window depth in [0, 1]) for `camera`.
double eye_distance(double d, const Camera& camera, DepthDirection direction) {
  const double n = camera.near_plane, f = camera.far_plane;
  const bool reversed = direction == DepthDirection::Reversed;
  if (camera.projection == Camera::Projection::Orthographic)
    return reversed ? f - d * (f - n) : n + d * (f - n);
  if (reversed) return n * f / (n + d * (f - n));
  const double z_ndc = 2.0 * d - 1.0;
  return 2.0 * n * f / (f + n - z_ndc * (f - n));
}

/// Values spread over their own range, nearest (smallest) at 1: the pictures' common last step.
Image spread_picture(int width, int height, const std::vector<double>& values,
                     const std::vector<bool>& drawn) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (drawn[i] && std::isfinite(values[i])) lo = std::min(lo, values[i]), hi = std::max(hi, values[i]);
  Image picture(width, height, Color(0, 0, 0, 1));
  const double range = hi > lo ? hi - lo : 1.0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x;
      if (!drawn[i] || !std::isfinite(values[i])) continue;
      picture.at(x, y) = ramp_colour(static_cast<float>(1.0 - (values[i] - lo) / range));
    }
  return picture;
}

}  // namespace

BufferView depth_buffer_view() {
  return {"depth",
          "the depth buffer, linearised to eye distance and spread from nearest (yellow) to farthest (blue); "
          "black where nothing was drawn"};
}

Color ramp_colour(float t) {
  const float s = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * static_cast<float>(kRamp.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(s), kRamp.size() - 2);
  const float f = s - static_cast<float>(i);
  Color c(0, 0, 0, 1);
  for (int k = 0; k < 3; ++k) c[k] = kRamp[i][k] + f * (kRamp[i + 1][k] - kRamp[i][k]);
  return c;
}

Image depth_picture(const DepthBuffer& depth, const Camera& camera, DepthDirection direction) {
  const float clear = direction == DepthDirection::Reversed ? 0.0f : 1.0f;
  const std::size_t count =
      static_cast<std::size_t>(depth.width()) * static_cast<std::size_t>(depth.height());
  std::vector<double> distance(count);
  std::vector<bool> drawn(count);
  for (int y = 0; y < depth.height(); ++y)
    for (int x = 0; x < depth.width(); ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(depth.width()) + x;
      drawn[i] = depth.at(x, y) != clear;
      distance[i] = eye_distance(depth.at(x, y), camera, direction);
    }
  return spread_picture(depth.width(), depth.height(), distance, drawn);
}

Image shadow_map_picture(int size, const std::vector<float>& depth) {
  std::vector<double> values(depth.begin(), depth.end());
  std::vector<bool> drawn(depth.size());
  for (std::size_t i = 0; i < depth.size(); ++i) drawn[i] = depth[i] < 1.0f;
  values.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size), 1.0);
  drawn.resize(values.size(), false);
  return spread_picture(size, size, values, drawn);
}

}  // namespace gfxlab

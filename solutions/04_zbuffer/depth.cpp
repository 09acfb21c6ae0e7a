// 04.1, 04.2 and 04.4 — Depth storage, the depth test and the depth clear (reference solution).
#include <algorithm>
#include <cmath>

#include "contracts/zbuffer.h"

namespace gfxlab::zbuffer {

float quantize_depth(float z, DepthFormat format) {
  if (std::isnan(z)) return clear_depth_value(format);
  const float clamped = std::clamp(z, 0.0f, 1.0f);
  switch (format) {
    case DepthFormat::Unorm16:
    case DepthFormat::Unorm24: {
      // n-bit fixed point: the nearest of the 2^n - 1 steps (double, so 2^24 - 1 steps are exact).
      const double steps = format == DepthFormat::Unorm16 ? 65535.0 : 16777215.0;
      return static_cast<float>(std::floor(static_cast<double>(clamped) * steps + 0.5) / steps);
    }
    case DepthFormat::Float32:
    case DepthFormat::ReversedFloat32:
      return clamped;
  }
  return clamped;
}

bool depth_test(float incoming, float stored, DepthCompare compare) {
  switch (compare) {
    case DepthCompare::Never:
      return false;
    case DepthCompare::Less:
      return incoming < stored;
    case DepthCompare::Equal:
      return incoming == stored;
    case DepthCompare::LessEqual:
      return incoming <= stored;
    case DepthCompare::Greater:
      return incoming > stored;
    case DepthCompare::NotEqual:
      return incoming != stored;
    case DepthCompare::GreaterEqual:
      return incoming >= stored;
    case DepthCompare::Always:
      return true;
  }
  return false;
}

float clear_depth_value(DepthFormat format) {
  return format == DepthFormat::ReversedFloat32 ? 0.0f : 1.0f;
}

void clear_depth(DepthBuffer& depth, DepthFormat format) {
  depth.clear(clear_depth_value(format));
}

}  // namespace gfxlab::zbuffer

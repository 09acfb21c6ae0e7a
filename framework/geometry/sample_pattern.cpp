#include "geometry/sample_pattern.h"

#include <string>

#include "core/errors.h"

namespace gfxlab {

namespace {

/// llvmpipe's 4x positions, in eighths of a pixel from the bottom-left corner.
constexpr int kFourX[4][2] = {{3, 1}, {7, 3}, {1, 5}, {5, 7}};

}  // namespace

SamplePattern sample_pattern(int samples) {
  SamplePattern pattern;
  const std::int64_t eighth = kFixedOne / 8;
  const std::int64_t half = kFixedOne / 2;
  switch (samples) {
    case 1:
      pattern.offsets = {{0, 0}};
      break;
    case 4:
      for (const auto& p : kFourX) pattern.offsets.push_back({p[0] * eighth - half, p[1] * eighth - half});
      break;
    case 16:
      // Quarters in GL's order for a 2x2 block: bottom-left, bottom-right, top-left, top-right.
      for (int qy = 0; qy < 2; ++qy)
        for (int qx = 0; qx < 2; ++qx)
          for (const auto& p : kFourX)
            pattern.offsets.push_back(
                {qx * half + p[0] * eighth / 2 - half, qy * half + p[1] * eighth / 2 - half});
      break;
    default:
      throw InputError("samples per pixel must be 1, 4 or 16, got " + std::to_string(samples));
  }
  return pattern;
}

}  // namespace gfxlab

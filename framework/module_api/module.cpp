#include "module_api/module.h"

#include "image/compare.h"

namespace gfxlab {

std::vector<Metric> image_difference_metrics(const Image& a, const Image& b, const std::string& prefix,
                                             int steps) {
  const ImageDiff diff = compare_images(a, b, steps);
  return {
      {prefix + "pixels_over_" + std::to_string(steps), static_cast<double>(diff.differing_pixels), "pixels"},
      {prefix + "max_abs", static_cast<double>(diff.max_abs_any()), "8-bit steps"},
      {prefix + "mean_abs", diff.mean_abs_rgb(), "8-bit steps"}};
}

}  // namespace gfxlab

#include "module_api/module.h"

#include <cstdlib>

#include "image/compare.h"

namespace gfxlab {

Metric Module::truth_error(const RenderRequest& request, const Image& image, const Image& truth) const {
  (void)request;
  double sum = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      for (int k = 0; k < 4; ++k)
        sum += std::abs(int{quantize_channel(image.at(x, y)[k])} - int{quantize_channel(truth.at(x, y)[k])});
  const double count = 4.0 * image.width() * image.height();
  return {"mean_abs_error", count > 0 ? sum / count : 0.0, "8-bit steps"};
}

std::vector<Metric> image_difference_metrics(const Image& a, const Image& b, const std::string& prefix,
                                             int steps) {
  const ImageDiff diff = compare_images(a, b, steps);
  return {
      {prefix + "pixels_over_" + std::to_string(steps), static_cast<double>(diff.differing_pixels), "pixels"},
      {prefix + "max_abs", static_cast<double>(diff.max_abs_any()), "8-bit steps"},
      {prefix + "mean_abs", diff.mean_abs_rgb(), "8-bit steps"}};
}

}  // namespace gfxlab

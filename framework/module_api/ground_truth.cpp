#include "module_api/ground_truth.h"

#include <cstdlib>

#include "image/compare.h"

namespace gfxlab {

Metric GroundTruth::error(const RenderRequest& request, const Image& image, const Image& truth) const {
  (void)request;
  double sum = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      for (int k = 0; k < 4; ++k)
        sum += std::abs(int{quantize_channel(image.at(x, y)[k])} - int{quantize_channel(truth.at(x, y)[k])});
  const double count = 4.0 * image.width() * image.height();
  return {"mean_abs_error", count > 0 ? sum / count : 0.0, "8-bit steps"};
}

std::vector<Metric> cpu_gl_metrics(const Module& module, const GroundTruth* truth,
                                   const RenderRequest& request, const Image& cpu, const Image& gl) {
  std::vector<Metric> metrics = module.metrics(request, cpu, gl);
  if (truth)
    for (Metric& m : truth->comparison(request, cpu, gl)) metrics.push_back(std::move(m));
  return metrics;
}

}  // namespace gfxlab

// Module 04's ground truth (module_api/ground_truth.h): the truly visible surface of truth.h, and
// the wrong and tie pixels against it.
#include <cstddef>
#include <cstdlib>
#include <memory>

#include "image/compare.h"
#include "module_api/ground_truth.h"
#include "modules/04_zbuffer/truth.h"

namespace gfxlab {

namespace {

using namespace zbuffer;

class ZbufferTruth final : public GroundTruth {
 public:
  /// The truly visible surface's colour at every pixel centre (zbuffer_truth.h), whatever `method` says.
  std::optional<Image> image(const RenderRequest& request) const override {
    return true_visibility(request.scene, request.width, request.height, depth_setup(request.parameters))
        .color;
  }

  /// The share of pixels showing another surface than the true one: some RGB channel more than
  /// kWrongPixelSteps 8-bit steps from the truth's colour. Unit: % of the image's pixels.
  Metric error(const RenderRequest& request, const Image& image, const Image& truth) const override {
    (void)request;
    std::size_t wrong = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        for (int k = 0; k < 3; ++k)
          if (std::abs(int{quantize_channel(image.at(x, y)[k])} - int{quantize_channel(truth.at(x, y)[k])}) >
              kWrongPixelSteps) {
            ++wrong;
            break;
          }
    const double total = static_cast<double>(image.width()) * image.height();
    return {"wrong_pixels", total > 0 ? 100.0 * static_cast<double>(wrong) / total : 0.0, "% of pixels"};
  }

  /// Against the truth: wrong pixels of each version; CPU against GL: differing pixels at ties
  /// (allowed) and elsewhere (should be none), and the number of tie pixels.
  std::vector<Metric> comparison(const RenderRequest& request, const Image& cpu,
                                 const Image& gl) const override {
    const TrueVisibility truth =
        true_visibility(request.scene, request.width, request.height, depth_setup(request.parameters));
    const Agreement agreement = cpu_gl_agreement(truth, cpu, gl);
    return {{"cpu_wrong_pixels", static_cast<double>(wrong_pixels(truth, cpu)), "pixels"},
            {"gl_wrong_pixels", static_cast<double>(wrong_pixels(truth, gl)), "pixels"},
            {"tie_pixels", static_cast<double>(agreement.ties), "pixels"},
            {"cpu_gl_differing_at_ties", static_cast<double>(agreement.differing_at_ties), "pixels"},
            {"cpu_gl_differing_elsewhere", static_cast<double>(agreement.differing_elsewhere), "pixels"}};
  }
};

}  // namespace

std::unique_ptr<GroundTruth> make_zbuffer_truth(const ModuleName&) {
  return std::make_unique<ZbufferTruth>();
}

}  // namespace gfxlab

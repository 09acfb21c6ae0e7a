// Module 05's ground truth (module_api/ground_truth.h): the exact sphere's shading of truth.h.
#include <memory>
#include <vector>

#include "module_api/ground_truth.h"
#include "modules/05_shading/pipeline.h"
#include "modules/05_shading/truth.h"

namespace gfxlab {

namespace {

using namespace shading;

class ShadingTruth final : public GroundTruth {
 public:
  /// Per-pixel shading of the exact sphere (shading_truth.h) for scenes with one uv_sphere.
  std::optional<Image> image(const RenderRequest& request) const override {
    return exact_sphere_image(request.scene, request.width, request.height,
                              shading_setup(request.parameters).specular);
  }

  /// Mean absolute 8-bit error (RGB) over the pixels covered by the exact sphere or by the image
  /// (a pixel not equal to the background).
  Metric error(const RenderRequest& request, const Image& image, const Image& truth) const override {
    std::vector<bool> covered;
    exact_sphere_image(request.scene, request.width, request.height,
                       shading_setup(request.parameters).specular, &covered);
    const bool sphere = covered.size() == static_cast<std::size_t>(image.width()) * image.height();
    const CoveredDifference d =
        covered_difference(request.scene.background, image, truth, sphere ? &covered : nullptr);
    return {"mean_abs_error_covered", d.mean, "8-bit steps"};
  }
};

}  // namespace

std::unique_ptr<GroundTruth> make_shading_truth(const ModuleName&) {
  return std::make_unique<ShadingTruth>();
}

}  // namespace gfxlab

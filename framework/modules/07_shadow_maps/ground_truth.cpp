// Module 07's ground truth (module_api/ground_truth.h): the ray-cast visibility of truth.h, and the
// wrongly lit and wrongly shadowed pixels against it.
#include <memory>

#include "module_api/ground_truth.h"
#include "modules/07_shadow_maps/pipeline.h"
#include "modules/07_shadow_maps/truth.h"

namespace gfxlab {

namespace {

using namespace shadow_maps;

class ShadowMapsTruth final : public GroundTruth {
 public:
  /// The ray-cast visibility of the first shadow-casting light (shadow_maps_truth.h), for the
  /// visibility view only (a shaded image cannot be classified lit or shadowed).
  std::optional<Image> image(const RenderRequest& request) const override {
    if (shadow_setup(request.parameters).view != View::Visibility) return std::nullopt;
    return shadow_truth_image(request.scene, request.width, request.height);
  }

  /// Wrongly lit plus wrongly shadowed pixels.
  Metric error(const RenderRequest& request, const Image& image, const Image& truth) const override {
    const ShadowErrors e = shadow_errors(image, truth, request.scene.background);
    return {"wrong_pixels", static_cast<double>(e.wrongly_lit + e.wrongly_shadowed), "pixels"};
  }

  /// The two kinds of wrong pixel apart, and how many pixels were counted.
  std::vector<Metric> details(const RenderRequest& request, const Image& image, const Image& truth,
                              GlSession* gl) const override {
    (void)gl;
    const ShadowErrors e = shadow_errors(image, truth, request.scene.background);
    return {{"wrongly_lit", static_cast<double>(e.wrongly_lit), "pixels"},
            {"wrongly_shadowed", static_cast<double>(e.wrongly_shadowed), "pixels"},
            {"counted", static_cast<double>(e.counted), "pixels"}};
  }
};

}  // namespace

std::unique_ptr<GroundTruth> make_shadow_maps_truth(const ModuleName&) {
  return std::make_unique<ShadowMapsTruth>();
}

}  // namespace gfxlab

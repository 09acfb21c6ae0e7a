// Module 03's ground truth (module_api/ground_truth.h): the exact coverage and colour of truth.h.
#include <memory>

#include "module_api/ground_truth.h"
#include "modules/03_barycentrics/truth.h"

namespace gfxlab {

namespace {

class BarycentricsTruth final : public GroundTruth {
 public:
  std::optional<Image> image(const RenderRequest& request) const override {
    const barycentrics::ClipScene scene =
        barycentrics::clip_scene(request.scene, request.width, request.height, request.log);
    request.log.stage(
        "ground truth: exact coverage of each pixel centre and the perspective-correct colour from "
        "homogeneous "
        "barycentric coordinates, double precision, unsnapped corners");
    return barycentrics::exact_image(scene, request.width, request.height, request.scene.background);
  }
};

}  // namespace

std::unique_ptr<GroundTruth> make_barycentrics_truth(const ModuleName&) {
  return std::make_unique<BarycentricsTruth>();
}

}  // namespace gfxlab

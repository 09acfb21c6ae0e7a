// Module 06's ground truth (module_api/ground_truth.h): the exact texture of truth.h.
#include <memory>

#include "module_api/ground_truth.h"
#include "modules/06_texturing/scene.h"
#include "modules/06_texturing/truth.h"

namespace gfxlab {

namespace {

using namespace texturing;

class TexturingTruth final : public GroundTruth {
 public:
  /// 64 samples per pixel of the exact texture on the exact surface (texturing_truth.h), for scenes
  /// it can ray-cast (few triangles, no environment).
  std::optional<Image> image(const RenderRequest& request) const override {
    return true_texture_image(request.scene, request.width, request.height,
                              texturing_setup(request.parameters));
  }
};

}  // namespace

std::unique_ptr<GroundTruth> make_texturing_truth(const ModuleName&) {
  return std::make_unique<TexturingTruth>();
}

}  // namespace gfxlab

// Module 02's ground truth (module_api/ground_truth.h): exact coverage of truth.h.
#include <memory>

#include "module_api/ground_truth.h"
#include "modules/02_triangles/truth.h"

namespace gfxlab {

namespace {

using triangles::PreparedTriangles;

class TrianglesTruth final : public GroundTruth {
 public:
  std::optional<Image> image(const RenderRequest& request) const override {
    const PreparedTriangles prepared = triangles::prepare_triangles(
        request.scene.triangles, request.scene.file, request.width, request.height, request.log);
    request.log.stage("ground truth: 256 samples per pixel (16x16 grid), double precision, box average");
    return triangles::coverage_ground_truth(prepared, request.width, request.height,
                                            request.scene.background);
  }
};

}  // namespace

std::unique_ptr<GroundTruth> make_triangles_truth(const ModuleName&) {
  return std::make_unique<TrianglesTruth>();
}

}  // namespace gfxlab

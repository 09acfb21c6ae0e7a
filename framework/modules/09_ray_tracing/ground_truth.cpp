// Module 09's ground truth (module_api/ground_truth.h): the scene traced brute force in double
// (truth.h), and each version's pixels and camera-ray hits against it.
#include <algorithm>
#include <memory>
#include <string>

#include "contracts/ray_tracing.h"
#include "core/recent_cache.h"
#include "module_api/ground_truth.h"
#include "modules/09_ray_tracing/pipeline.h"
#include "modules/09_ray_tracing/scene.h"
#include "modules/09_ray_tracing/truth.h"

namespace gfxlab {

namespace {

using namespace ray_tracing;

/// The reference image of a request, remembered (the sweep asks for each triangle count).
Image cached_reference(const Scene& scene, const RayTracingSetup& setup, int width, int height) {
  static RecentCache<Image> cache(8);
  const std::shared_ptr<const TracedScene> traced = traced_scene(scene, setup.triangles);
  const std::string key = traced->key + "\n" + std::to_string(width) + "x" + std::to_string(height) + "/" +
                          std::to_string(setup.trace.max_depth);
  return *cache.get(key, [&] { return reference_image(*traced, width, height, setup.trace.max_depth); });
}

class RayTracingTruth final : public GroundTruth {
 public:
  /// The scene traced brute force in double precision (truth.h), for this request's triangle count.
  std::optional<Image> image(const RenderRequest& request) const override {
    return cached_reference(request.scene, ray_tracing_setup(request.parameters), request.width,
                            request.height);
  }

  /// Pixels more than 2 steps from the double-precision brute force of this request's triangle count
  /// (the sweep's truth is the base request's, so it is made again for each count).
  Metric error(const RenderRequest& request, const Image& image, const Image& truth) const override {
    (void)truth;
    const Image reference =
        cached_reference(request.scene, ray_tracing_setup(request.parameters), request.width, request.height);
    return image_difference_metrics(image, reference, "truth_", 2).front();
  }

  /// For the CPU version: the build and the camera rays alone, timed, with the boxes and triangles
  /// tested per ray, and the camera-ray hits that differ from brute force over the same triangle test
  /// (any is a defect).
  std::vector<Metric> details(const RenderRequest& request, const Image& image, const Image& truth,
                              GlSession* gl) const override {
    (void)image, (void)truth;
    if (gl) return {};
    const RayTracingSetup setup = ray_tracing_setup(request.parameters);
    const std::shared_ptr<const TracedScene> scene = traced_scene(request.scene, setup.triangles);
    const Accelerator accel = build_accelerator(*scene, setup);
    const PrimaryHits hits = primary_hits(*scene, accel, setup.watertight, request.width, request.height);
    const PrimaryHits brute =
        primary_hits(*scene, Accelerator{}, setup.watertight, request.width, request.height);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < hits.hits.size(); ++i)
      differ +=
          hits.hits[i].primitive != brute.hits[i].primitive || hits.hits[i].t != brute.hits[i].t ? 1 : 0;
    const double rays = static_cast<double>(std::max<std::size_t>(hits.hits.size(), 1));
    return {{"build_ms", accel.build_ms, "ms"},
            {"trace_ms", hits.ms, "ms (camera rays)"},
            {"rays_per_second", hits.ms > 0 ? rays / (hits.ms / 1000.0) : 0.0, "rays/s"},
            {"nodes_per_ray", static_cast<double>(hits.stats.nodes) / rays, "boxes"},
            {"triangles_per_ray", static_cast<double>(hits.stats.primitives) / rays, "tests"},
            {"hits_unlike_brute_force", static_cast<double>(differ), "pixels"}};
  }
};

}  // namespace

std::unique_ptr<GroundTruth> make_ray_tracing_truth(const ModuleName&) {
  return std::make_unique<RayTracingTruth>();
}

}  // namespace gfxlab

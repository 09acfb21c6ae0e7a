#pragma once
// Module 09's framework side, shared by its CPU and GL versions, its ground truth, checks and tests.
//
//   scene --traced_scene--> triangles (world space), spheres, planes, lights, camera
//   accel knob --build_accelerator (09.3 build_bvh / 09.5 build_kdtree, your C++)--> the structure,
//        or none (brute force) for `none` and for scenes of at most kBruteForceLimit triangles
//   CPU: per pixel centre camera_ray (09.1) --> trace (09.6) on TracedRayScene, whose nearest hit
//        and shadow tests run your traversal (09.4 / 09.5) and triangle tests (09.2)
//   GL:  the BVH (SAH, or one leaf for brute force) and triangles in buffer textures --> your
//        ray_tracing.frag traces every fragment (09.7)

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "contracts/ray_tracing.h"
#include "core/stage_log.h"
#include "image/image.h"
#include "modules/09_ray_tracing/scene.h"

namespace gfxlab::ray_tracing {

/// Scenes with at most this many triangles are traced brute force whatever the knob says.
inline constexpr std::size_t kBruteForceLimit = 16;

/// The acceleration structure over a scene's triangles, built by the student's code.
struct Accelerator {
  Accel kind = Accel::None;  ///< what was built (None: brute force)
  Bvh bvh;
  KdTree kd;
  double build_ms = 0;
  /// For --verbose: "bvh_sah: 1234 nodes, built in 12.3 ms" or why there is none.
  std::string describe;
};

/// Builds what `setup.accel` asks for over the scene's triangles (nothing for none, or for at most
/// kBruteForceLimit triangles), timed.
Accelerator build_accelerator(const TracedScene& scene, const RayTracingSetup& setup);

/// build_accelerator's result for a scene and setup, remembered for the last few (the viewer renders
/// each frame, the sweep each point several times).
std::shared_ptr<const Accelerator> cached_accelerator(const std::shared_ptr<const TracedScene>& scene,
                                                      const RayTracingSetup& setup);

/// One leaf over every triangle in index order: the GL version's brute force.
Bvh single_leaf(std::size_t triangles, const Aabb& bounds);

/// The nearest triangle hit through `accel` (brute force: every triangle, in index order).
Hit nearest_triangle(const TracedScene& scene, const Accelerator& accel, const Ray& ray, bool watertight,
                     TraversalStats* stats);

/// The framework's RayScene for 09.6: triangles through the accelerator, then spheres and planes
/// (their hit ids follow the triangles', so ties go to the triangle); shadow tests likewise.
class TracedRayScene final : public RayScene {
 public:
  TracedRayScene(const TracedScene& scene, const Accelerator& accel, bool watertight);
  SurfaceHit closest(const Ray& ray) const override;
  bool occluded(const Ray& ray) const override;
  const std::vector<Light>& lights() const override { return scene_.lights; }
  glm::vec3 background() const override { return scene_.background; }
  /// The surface of a hit (point from the barycentrics, interpolated normal, material); `ray` gives
  /// spheres' and planes' points.
  SurfaceHit surface(const Hit& hit, const Ray& ray) const;
  /// The nearest hit over every primitive: triangles first, then spheres, then planes.
  Hit nearest(const Ray& ray, TraversalStats* stats) const;
  /// Everything the traversals did since construction (primary and secondary rays).
  const TraversalStats& stats() const { return stats_; }

 private:
  const TracedScene& scene_;
  const Accelerator& accel_;
  bool watertight_;
  mutable TraversalStats stats_;
};

/// What the CPU render measured.
struct CpuTrace {
  double trace_ms = 0;
  std::uint64_t rays = 0;            ///< camera rays
  TraversalStats primary;            ///< of the camera rays' nearest hits
  std::vector<std::uint32_t> nodes;  ///< per pixel (row-major from the bottom): boxes tested, all its rays
};

/// The CPU version: trace() (09.6) of each pixel centre's camera ray (09.1) into `framebuffer`.
CpuTrace render_traced_cpu(const TracedScene& scene, const Accelerator& accel, const RayTracingSetup& setup,
                           Framebuffer& framebuffer, StageLog& log);

/// The camera rays' nearest hits only (no shading), through `accel`: for the checks' identical-hit
/// test, the sweep and the heat map.
struct PrimaryHits {
  std::vector<Hit> hits;             ///< per pixel, row-major from the bottom
  std::vector<std::uint32_t> nodes;  ///< boxes tested per pixel
  TraversalStats stats;
  double ms = 0;
};
PrimaryHits primary_hits(const TracedScene& scene, const Accelerator& accel, bool watertight, int width,
                         int height);

/// The heat map of boxes tested per pixel: black 0, the ramp up to the image's largest count.
Image nodes_picture(const std::vector<std::uint32_t>& nodes, int width, int height);

}  // namespace gfxlab::ray_tracing

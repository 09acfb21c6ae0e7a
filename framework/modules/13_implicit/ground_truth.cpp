// Module 13's ground truth (module_api/ground_truth.h):
//  - sphere tracing: each pixel's first hit by the reference march that cannot overstep (truth.h
//    reference_first_hit: safety 1 / L, tolerance 1e-12, bisection), against the version's march:
//    the depth error (largest and mean over the pixels both hit), the pixels the version misses or
//    tunnels through (no hit, or a hit past the true first one by more than 1e-3 of the bounds),
//    false hits, the step-limit pixels and the evaluations a ray; for the GL version its
//    implicit.glsl marches every pixel's camera ray again as a probe (transform feedback);
//  - marching cubes: the mesh's vertices' and triangle centres' distance from the surface
//    (|f| / L: a distance for exact SDFs), area and volume against the analytic values for a single
//    sphere or torus, else against the reference's mesh at twice the resolution, and whether it
//    is closed.
// The truth picture is the reference's hits shaded by the same lighting (the CPU path), for both
// methods: the mesh approximates the same surface.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/recent_cache.h"
#include "module_api/ground_truth.h"
#include "module_api/module.h"
#include "modules/13_implicit/cases.h"
#include "modules/13_implicit/gl.h"
#include "modules/13_implicit/pipeline.h"
#include "modules/13_implicit/scene.h"
#include "modules/13_implicit/truth.h"
#include "scene/objects.h"

namespace gfxlab {

namespace {

using namespace implicit;

/// Every pixel's true first hit (-1: none).
std::vector<double> march_true_hits(const ImplicitScene& scene, const Camera& camera, int width, int height) {
  const CameraFrame frame = camera_frame(camera);
  std::vector<double> out;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Ray ray = camera_ray(frame, x + 0.5, y + 0.5, width, height, scene.lo, scene.hi);
      const std::optional<double> t =
          ray.t_max < ray.t_min ? std::nullopt : reference_first_hit(scene.tree, ray, scene.lipschitz);
      out.push_back(t ? *t : -1.0);
    }
  return out;
}

/// march_true_hits for `request`'s (staged) scene, remembered for the last few: a sweep asks for the same
/// scene, camera and size at every knob value and for both versions, and the truth does not change
/// with the knob.
std::shared_ptr<const std::vector<double>> true_hits(const RenderRequest& request,
                                                     const StagedScene& staged) {
  static RecentCache<std::vector<double>> cache(4);
  const std::string key = request.scene.file + "\n" + request.scene.section("implicit")->dump() + "\n" +
                          request.scene.camera->dump() + "\n" + staged.edit + "\n" +
                          std::to_string(request.width) + "x" + std::to_string(request.height);
  return cache.get(key, [&] {
    return march_true_hits(*staged.scene, scene_camera(request.scene), request.width, request.height);
  });
}

std::vector<Metric> march_metrics(const ImplicitScene& scene, const std::vector<double>& truth,
                                  const std::vector<MarchResult>& marches) {
  const double slack = 1e-3 * glm::length(scene.hi - scene.lo);
  double worst = 0, sum = 0, evaluations = 0;
  std::size_t both = 0, missed = 0, tunnelled = 0, false_hits = 0, limit = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const MarchResult& m = marches[i];
    evaluations += m.steps;
    if (m.status == MarchStatus::StepLimit) ++limit;
    const bool hit = m.status == MarchStatus::Hit;
    if (truth[i] < 0) {
      if (hit) ++false_hits;
      continue;
    }
    if (!hit) {
      ++missed;
      continue;
    }
    if (m.t > truth[i] + slack) ++tunnelled;
    const double e = std::abs(m.t - truth[i]);
    worst = std::max(worst, e);
    sum += e;
    ++both;
  }
  const double n = static_cast<double>(std::max<std::size_t>(truth.size(), 1));
  return {{"geometric_error", both ? sum / static_cast<double>(both) : 0.0, "scene units (mean depth error)"},
          {"depth_error_max", worst, "scene units (t against the true first hit)"},
          {"depth_error_mean", both ? sum / static_cast<double>(both) : 0.0, "scene units"},
          {"missed_pixels", static_cast<double>(missed), "pixels (a surface the march did not find)"},
          {"tunnelled_pixels", static_cast<double>(tunnelled), "pixels (a hit past the first surface)"},
          {"false_hit_pixels", static_cast<double>(false_hits), "pixels"},
          {"step_limit_pixels", static_cast<double>(limit), "pixels"},
          {"evaluations_per_ray", evaluations / n, "evaluations"}};
}

/// Area and volume of the scene's surface when it is one sphere or torus; nothing otherwise.
std::optional<std::pair<double, double>> analytic_measures(const ImplicitScene& scene) {
  if (scene.tree.primitives.size() != 1) return std::nullopt;
  const Primitive& p = scene.tree.primitives[0];
  if (p.twist != 0 || p.displace != 0) return std::nullopt;
  if (p.shape == Shape::Sphere)
    return std::make_pair(4 * M_PI * p.radius * p.radius, 4.0 / 3.0 * M_PI * std::pow(p.radius, 3));
  if (p.shape == Shape::Torus)
    return std::make_pair(4 * M_PI * M_PI * p.radius * p.minor,
                          2 * M_PI * M_PI * p.radius * p.minor * p.minor);
  return std::nullopt;
}

class ImplicitTruth final : public GroundTruth {
 public:
  explicit ImplicitTruth(const ModuleName& name) : folder_(name.folder()) {}

  std::optional<Image> image(const RenderRequest& request) const override {
    const StagedScene staged = staged_scene(request.scene, request.parameters);
    const std::shared_ptr<const ImplicitScene>& scene = staged.scene;
    const ImplicitSettings& settings = staged.settings;
    // The true surface, whichever method draws it: the mesh is an approximation of this picture too.
    const std::shared_ptr<const std::vector<double>> hits = true_hits(request, staged);
    const std::vector<double>& truth = *hits;
    PixelMarches marches;
    marches.width = request.width;
    marches.height = request.height;
    for (const double t : truth)
      marches.results.push_back({t < 0 ? MarchStatus::Miss : MarchStatus::Hit, t, 0});
    Framebuffer framebuffer(request.width, request.height, false, request.scene.background);
    StageLog log;
    shade_marches_cpu(request.scene, *scene, settings, marches, framebuffer, log);
    return framebuffer.color;
  }

  std::vector<Metric> details(const RenderRequest& request, const Image& image, const Image& truth_image,
                              GlSession* gl) const override {
    (void)image, (void)truth_image;
    const StagedScene staged = staged_scene(request.scene, request.parameters);
    const std::shared_ptr<const ImplicitScene>& scene = staged.scene;
    const ImplicitSettings& settings = staged.settings;
    if (settings.method == Method::MarchingCubes) return mesh_metrics(*scene, settings);
    const Camera camera = scene_camera(request.scene);
    const std::shared_ptr<const std::vector<double>> hits = true_hits(request, staged);
    const std::vector<double>& truth = *hits;
    if (!gl) {
      const PixelMarches marches = march_pixels(*scene, settings, camera, request.width, request.height);
      return march_metrics(*scene, truth, marches.results);
    }
    const CameraFrame frame = camera_frame(camera);
    std::vector<Ray> probes;
    for (int y = 0; y < request.height; ++y)
      for (int x = 0; x < request.width; ++x)
        probes.push_back(
            camera_ray(frame, x + 0.5, y + 0.5, request.width, request.height, scene->lo, scene->hi));
    const std::vector<ProbeResult> results = probe_gl(scene->tree, settings, probes, *gl, folder_);
    std::vector<MarchResult> marches;
    for (std::size_t i = 0; i < results.size(); ++i) {
      if (probes[i].t_max < probes[i].t_min) {
        marches.push_back({MarchStatus::Miss, 0, 0});
        continue;
      }
      const ProbeResult& r = results[i];
      marches.push_back({static_cast<MarchStatus>(static_cast<int>(std::lround(r.march.z))), r.march.x,
                         static_cast<int>(r.march.w)});
    }
    return march_metrics(*scene, truth, marches);
  }

  /// Sphere tracing: the mean depth error; marching cubes (`--knob resolution`): the mesh's largest
  /// distance from the surface at its vertices and triangle centres.
  std::string sweep_error() const override { return "geometric_error"; }

 private:
  std::vector<Metric> mesh_metrics(const ImplicitScene& scene, const ImplicitSettings& settings) const {
    StageLog log;
    const ExtractedMesh mesh = extract_mesh(scene, settings, log);
    const MeshMeasures m = measure_mesh(mesh.mesh);
    double vertex = 0, centre = 0;
    for (const Vec3& v : mesh.mesh.vertices)
      vertex = std::max(vertex, std::abs(reference_distance(scene.tree, v)));
    for (const std::array<int, 3>& t : mesh.mesh.triangles) {
      const Vec3 c = (mesh.mesh.vertices[static_cast<std::size_t>(t[0])] +
                      mesh.mesh.vertices[static_cast<std::size_t>(t[1])] +
                      mesh.mesh.vertices[static_cast<std::size_t>(t[2])]) /
                     3.0;
      centre = std::max(centre, std::abs(reference_distance(scene.tree, c)));
    }
    std::optional<std::pair<double, double>> exact = analytic_measures(scene);
    std::string against = "analytic";
    if (!exact) {
      const MeshMeasures fine = measure_mesh(reference_marching_cubes(
          reference_grid(scene.tree, scene.lo, scene.hi, 2 * settings.resolution), 0.0));
      exact = std::make_pair(fine.area, fine.volume);
      against = "the reference mesh at twice the resolution";
    }
    return {{"geometric_error", std::max(vertex, centre) / scene.lipschitz,
             "scene units (largest distance from the surface)"},
            {"vertex_distance_max", vertex / scene.lipschitz, "scene units (|f| / L at the vertices)"},
            {"centre_distance_max", centre / scene.lipschitz, "scene units (at the triangles' centres)"},
            {"area_error_relative", std::abs(m.area - exact->first) / exact->first,
             "of the area (" + against + ")"},
            {"volume_error_relative", std::abs(m.volume - exact->second) / exact->second,
             "of the volume (" + against + ")"},
            {"open_edges", static_cast<double>(m.open_edges), "edges in one triangle only"},
            {"euler_characteristic", static_cast<double>(m.euler), ""},
            {"triangles", static_cast<double>(m.triangles), "triangles"},
            {"extract_ms", mesh.sample_ms + mesh.extract_ms, "ms (sampling and marching cubes)"}};
  }

  std::string folder_;
};

}  // namespace

std::unique_ptr<GroundTruth> make_implicit_truth(const ModuleName& name) {
  return std::make_unique<ImplicitTruth>(name);
}

}  // namespace gfxlab

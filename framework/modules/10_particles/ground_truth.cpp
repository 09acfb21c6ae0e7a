// Module 10's ground truth (module_api/ground_truth.h): the closed form or the framework's RK4 in
// double (truth.h), drawn, and the last run's position and energy errors against it.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "core/recent_cache.h"
#include "module_api/ground_truth.h"
#include "modules/10_particles/integrators.h"
#include "modules/10_particles/pipeline.h"
#include "modules/10_particles/scene.h"
#include "modules/10_particles/truth.h"

namespace gfxlab {

namespace {

using namespace particles;

/// The truth at `time` (a run's steps times its h: within half a step of the end time): the closed
/// form when the system has one and no collider, else the framework's RK4 in double at the scene's
/// h / 64.
State truth_state(const SimScene& scene, double time) {
  static RecentCache<State> cache(8);
  const double t = std::max(time, 0.0);
  return *cache.get(scene.key + "\n" + exact_text(t), [&] {
    if (scene.colliders.empty())
      if (const std::optional<AnalyticMotion> motion = analytic_motion(scene.system, scene.start))
        return motion->at(t);
    return reference_trajectory(scene.system, scene.contract_colliders(), scene.start, scene.h / 64.0, t);
  });
}

std::string truth_name(const SimScene& scene) {
  if (scene.colliders.empty())
    if (const std::optional<AnalyticMotion> motion = analytic_motion(scene.system, scene.start))
      return motion->name + " (closed form)";
  return "RK4 in double at h / 64";
}

/// The first run of the version that rendered `request` last, or null.
std::shared_ptr<const Trajectory> last_run_of(const RenderRequest& request) {
  return particles::last_run(run_key(request.scene, request.parameters));
}

class ParticlesTruth final : public GroundTruth {
 public:
  /// The scene's state at the request's time by its truth (closed form or RK4 at h / 64), drawn.
  std::optional<Image> image(const RenderRequest& request) const override {
    const SimSetup setup = sim_setup(request.parameters);
    const std::shared_ptr<const SimScene> scene = sim_scene(request.scene);
    const double time = std::min(setup.time, scene->end_time);
    Framebuffer fb(request.width, request.height, true, Color(scene->background, 1.0f));
    request.log.stage("truth: " + truth_name(*scene) + " at t = " + std::to_string(time) + " s");
    StageLog quiet;
    draw_mesh_cpu(*scene, state_mesh(*scene, truth_state(*scene, time)), fb, quiet);
    return fb.color;
  }

  /// The largest position error (m) at the request's time against the truth, of the version that
  /// rendered this request last (the sweep renders and measures each version in turn).
  Metric error(const RenderRequest& request, const Image& image, const Image& truth) const override {
    (void)image, (void)truth;
    const std::shared_ptr<const Trajectory> run = last_run_of(request);
    const std::shared_ptr<const SimScene> scene = sim_scene(request.scene);
    if (!run) return {"position_error", INFINITY, "m"};
    const double t = static_cast<double>(run->steps) * run->h;
    return {"position_error", position_error(run->state, truth_state(*scene, t)), "m"};
  }

  std::vector<Metric> details(const RenderRequest& request, const Image& image, const Image& truth,
                              GlSession* gl) const override {
    (void)image, (void)truth, (void)gl;
    const std::shared_ptr<const Trajectory> run = last_run_of(request);
    if (!run) return {};
    const std::shared_ptr<const SimScene> scene = sim_scene(request.scene);
    const double t = static_cast<double>(run->steps) * run->h;
    const double e_true = energy(scene->system, truth_state(*scene, t));
    const double e0 = std::abs(energy(scene->system, scene->start));
    const double steps = static_cast<double>(std::max<long long>(run->steps, 1));
    return {{"energy_error", std::abs(energy(scene->system, run->state) - e_true) / std::max(e0, 1e-12),
             "of |E0|"},
            {"us_per_step", run->step_ms * 1000.0 / steps, "us"},
            {"steps", static_cast<double>(run->steps), "steps"},
            {"bounded", run->blow_up ? 0.0 : 1.0, "1 yes, 0 no"},
            {"blow_up_step", run->blow_up ? static_cast<double>(run->blow_up->step) : -1.0, "step (-1 none)"},
            {"cg_iterations_max", static_cast<double>(run->cg_iterations), "iterations"}};
  }
};

}  // namespace

std::unique_ptr<GroundTruth> make_particles_truth(const ModuleName&) {
  return std::make_unique<ParticlesTruth>();
}

}  // namespace gfxlab

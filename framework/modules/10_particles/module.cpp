// Module 10 — Particles and springs: the wiring between the framework and the student's functions
// and shader.
#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include <glad/gl.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "contracts/particles.h"
#include "core/recent_cache.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"
#include "modules/10_particles/gl.h"
#include "modules/10_particles/pipeline.h"
#include "modules/10_particles/truth.h"

namespace gfxlab {

namespace {

using namespace particles;

/// The line between the two halves of a split view.
const Color kDivider(0.6f, 0.6f, 0.6f, 1.0f);

/// The integrators' names with a first choice in front ("scene" or "none").
std::vector<std::string> integrator_choices(const std::string& first) {
  std::vector<std::string> out = {first};
  for (int i = 0; i <= static_cast<int>(Integrator::BackwardEuler); ++i)
    out.push_back(integrator_name(static_cast<Integrator>(i)));
  return out;
}

/// One simulation to draw: its integrator and where in the image (the left or right half, or all).
struct Pane {
  Integrator integrator;
  int x = 0, width = 0;
};

/// The panes of a request: the whole image, or two halves with `beside` on the right.
std::vector<Pane> panes_of(const SimScene& scene, const SimSetup& setup, int width) {
  const Integrator main = setup.integrator.value_or(scene.integrator);
  if (!setup.beside) return {{main, 0, width}};
  return {{main, 0, width / 2}, {*setup.beside, width / 2, width - width / 2}};
}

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

/// The largest distance between two states' positions (m); infinity when their sizes differ.
double position_error(const State& a, const State& b) {
  if (a.x.size() != b.x.size()) return INFINITY;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.x.size(); ++i) worst = std::max(worst, glm::length(a.x[i] - b.x[i]));
  return worst;
}

class ParticlesModule final : public Module {
 public:
  ParticlesModule() {
    info_.number = "10";
    info_.slug = "particles";
    info_.title = "Particles and springs";
    info_.tasks = {
        {"10.1", 15,
         "forces: gravity, linear drag, damped springs over a network (coincident ends: no force)"},
        {"10.2", 20, "explicit integrators: explicit and symplectic Euler, velocity Verlet, RK4"},
        {"10.3", 20, "backward Euler linearised once: spring Jacobians and a matrix-free CG solve"},
        {"10.4", 15, "collisions: planes and spheres, restitution and friction, no tunnelling"},
        {"10.5", 10, "cloth: structural, shear and bend springs; vertex normals for shading"},
        {"10.6", 20, "GL version: the explicit integrators in a vertex shader by transform feedback"},
    };
    info_.parameters = {
        choice_parameter("integrator", integrator_choices("scene"), "scene",
                         "the time integrator (scene: the scene's own)"),
        choice_parameter("beside", integrator_choices("none"), "none",
                         "a second run with this integrator in the right half (split view)"),
        number_parameter("h_halvings", Parameter::Type::Int, 0, 6, "0",
                         "the step: the scene's h / 2^h_halvings"),
        number_parameter("time", Parameter::Type::Float, 0, 60, "60",
                         "simulated time (s), clamped to the scene's end time"),
        bool_parameter("reuse_runs", "true",
                       "continue the last run of the same scene, integrator and step (off: every render "
                       "simulates from the start, as the sweep times it)"),
    };
    info_.quality_knob = "h_halvings";
    info_.sweep_series = "integrator";
    info_.sweep_series_values = integrator_choices("scene");
    info_.sweep_series_values.erase(info_.sweep_series_values.begin());
    info_.sweep_sets = {"reuse_runs=false"};
    const std::string dir = "data/scenes/10_particles/";
    // The first is the default: the sweep's closed-form scene (a cloth's truth is RK4 at h / 64, seconds).
    info_.scenes = {dir + "damped_oscillator.json",   dir + "cloth_drape.json",
                    dir + "harmonic_oscillator.json", dir + "projectile_drag.json",
                    dir + "spring_pendulum.json",     dir + "stiff_chain.json",
                    dir + "bouncing_particles.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const SimSetup setup = sim_setup(request.parameters);
    const std::shared_ptr<const SimScene> scene = sim_scene(request.scene);
    const double h = step_of(*scene, setup);
    const int width = framebuffer.width(), height = framebuffer.height();
    std::vector<std::shared_ptr<const Trajectory>> runs;
    for (const Pane& pane : panes_of(*scene, setup, width)) {
      log_passes(*scene, pane.integrator, request.log);
      const std::shared_ptr<const Trajectory> run =
          simulate_cpu(*scene, pane.integrator, h, setup.time, request.log, setup.reuse_runs);
      runs.push_back(run);
      const DrawMesh mesh = state_mesh(*scene, run->state);
      if (pane.width == width) {
        draw_mesh_cpu(*scene, mesh, framebuffer, request.log);
        continue;
      }
      Framebuffer half(pane.width, height, true, Color(scene->background, 1.0f));
      draw_mesh_cpu(*scene, mesh, half, request.log);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < pane.width; ++x) framebuffer.set_pixel(pane.x + x, y, half.color.at(x, y));
      if (pane.x > 0)  // the divider
        for (int y = 0; y < height; ++y) framebuffer.set_pixel(pane.x, y, kDivider);
    }
    remember(request, runs, false);
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const SimSetup setup = sim_setup(request.parameters);
    const std::shared_ptr<const SimScene> scene = sim_scene(request.scene);
    const double h = step_of(*scene, setup);
    const int width = target.spec().width, height = target.spec().height;
    std::vector<std::shared_ptr<const Trajectory>> runs;
    for (const Pane& pane : panes_of(*scene, setup, width)) {
      log_passes(*scene, pane.integrator, request.log);
      const std::shared_ptr<const Trajectory> run = simulate_gl(
          *scene, pane.integrator, h, setup.time, gl, info_.folder(), request.log, setup.reuse_runs);
      runs.push_back(run);
      target.bind();
      draw_mesh_gl(*scene, state_mesh(*scene, run->state), pane.x, 0, pane.width, height, gl);
      if (pane.x > 0) {  // the divider
        glEnable(GL_SCISSOR_TEST);
        glScissor(pane.x, 0, 1, height);
        glClearColor(kDivider.r, kDivider.g, kDivider.b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
      }
    }
    glViewport(0, 0, width, height);
    request.log.stage("gl picture: particles_draw shaders, fixed lighting");
    remember(request, runs, true);
  }

  std::optional<TimeSpan> time_span(const Scene& scene, const ParameterValues& parameters) const override {
    const std::shared_ptr<const SimScene> sim = sim_scene(scene);
    return TimeSpan{sim->end_time, step_of(*sim, sim_setup(parameters))};
  }

  std::vector<PanelSeries> panel_series(const RenderRequest& request) const override {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<PanelSeries> out;
    for (const bool gl : {false, true}) {
      const Remembered& r = gl ? last_gl_ : last_cpu_;
      if (r.key != request_key(request)) continue;
      for (std::size_t i = 0; i < r.runs.size() && i < r.names.size(); ++i)
        out.push_back({std::string("energy, ") + (gl ? "gl " : "cpu ") + r.names[i], "J", r.runs[i]->energy});
    }
    return out;
  }

  /// The scene's state at the request's time by its truth (closed form or RK4 at h / 64), drawn.
  std::optional<Image> ground_truth(const RenderRequest& request) const override {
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
  Metric truth_error(const RenderRequest& request, const Image& image, const Image& truth) const override {
    (void)image, (void)truth;
    const std::shared_ptr<const Trajectory> run = last_run(request);
    const std::shared_ptr<const SimScene> scene = sim_scene(request.scene);
    if (!run) return {"position_error", INFINITY, "m"};
    const double t = static_cast<double>(run->steps) * run->h;
    return {"position_error", position_error(run->state, truth_state(*scene, t)), "m"};
  }

  std::vector<Metric> truth_details(const RenderRequest& request, const Image& image, const Image& truth,
                                    GlSession* gl) const override {
    (void)image, (void)truth, (void)gl;
    const std::shared_ptr<const Trajectory> run = last_run(request);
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

  /// CPU against GL: the pictures, and the largest distance between the two runs' particles.
  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    std::vector<Metric> out = image_difference_metrics(cpu, gl, "cpu_gl_", 2);
    const std::lock_guard<std::mutex> lock(mutex_);
    const std::string key = request_key(request);
    if (last_cpu_.key == key && last_gl_.key == key && !last_cpu_.runs.empty() && !last_gl_.runs.empty())
      out.push_back(
          {"cpu_gl_position_max", position_error(last_cpu_.runs[0]->state, last_gl_.runs[0]->state), "m"});
    return out;
  }

 private:
  /// The last render's runs of one version, with what they were made for.
  struct Remembered {
    std::string key;
    std::vector<std::shared_ptr<const Trajectory>> runs;
    std::vector<std::string> names;
  };

  static std::string request_key(const RenderRequest& request) {
    return request.scene.file + "\n" + request.scene.simulation->dump() + request.parameters.summary();
  }

  void remember(const RenderRequest& request, const std::vector<std::shared_ptr<const Trajectory>>& runs,
                bool gl) {
    const SimSetup setup = sim_setup(request.parameters);
    const std::shared_ptr<const SimScene> scene = sim_scene(request.scene);
    Remembered r{request_key(request), runs, {}};
    for (const Pane& pane : panes_of(*scene, setup, 2)) r.names.push_back(integrator_name(pane.integrator));
    const std::lock_guard<std::mutex> lock(mutex_);
    (gl ? last_gl_ : last_cpu_) = std::move(r);
    last_was_gl_ = gl;
  }

  std::shared_ptr<const Trajectory> last_run(const RenderRequest& request) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const Remembered& r = last_was_gl_ ? last_gl_ : last_cpu_;
    if (r.key != request_key(request) || r.runs.empty()) return nullptr;
    return r.runs.front();
  }

  ModuleInfo info_;
  mutable std::mutex mutex_;
  Remembered last_cpu_, last_gl_;
  bool last_was_gl_ = false;
};

}  // namespace

std::unique_ptr<Module> make_particles_module() {
  return std::make_unique<ParticlesModule>();
}

}  // namespace gfxlab

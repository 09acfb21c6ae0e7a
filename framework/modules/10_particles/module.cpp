// Module 10 — Particles and springs: the wiring between the framework and the student's functions
// and shader.
#include <algorithm>
#include <cmath>
#include <memory>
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

namespace gfxlab {

namespace {

using namespace particles;

/// The line between the two halves of a split view.
const Color kDivider(0.6f, 0.6f, 0.6f, 1.0f);

/// The integrators' names with a first choice in front ("scene" or "none").
std::vector<std::string> integrator_choices(const std::string& first) {
  std::vector<std::string> out = {first};
  for (const std::string& name : names_of(kIntegratorNames)) out.push_back(name);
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

class ParticlesModule final : public Module {
 public:
  explicit ParticlesModule(const ModuleName& name) {
    info_.name_from(name);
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
    const std::string dir = scenes_folder(info_.folder());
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
      draw_mesh_gl(*scene, state_mesh(*scene, run->state), pane.x, 0, pane.width, height, gl, info_.folder());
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

  /// The CPU run's trajectory to `time` (the first pane's integrator): each particle's position and
  /// velocity and the system's energy, at most kDataSamples times (every step when that fits).
  std::optional<DataTable> data_out(const RenderRequest& request) const override {
    const SimSetup setup = sim_setup(request.parameters);
    const std::shared_ptr<const SimScene> scene = sim_scene(request.scene);
    const double h = step_of(*scene, setup);
    const Integrator integrator = panes_of(*scene, setup, request.width).front().integrator;
    const long long steps = steps_for(*scene, h, setup.time);
    constexpr long long kDataSamples = 2000;
    const long long every = std::max<long long>(1, (steps + kDataSamples - 1) / kDataSamples);
    DataTable table;
    table.what = "trajectory of " + request.scene.file + ": " + integrator_name(integrator) +
                 ", h = " + exact_text(h) + " s, " + std::to_string(steps) + " steps, every " +
                 std::to_string(every) + " step(s)";
    table.columns = {"t", "step", "particle", "x", "y", "z", "vx", "vy", "vz", "energy"};
    for (const SampledState& s : run_cpu_samples(*scene, integrator, h, steps, every))
      for (std::size_t i = 0; i < s.state.x.size(); ++i) {
        const Vec3 x = s.state.x[i], v = s.state.v[i];
        table.rows.push_back({static_cast<double>(s.step) * h, static_cast<double>(s.step),
                              static_cast<double>(i), x.x, x.y, x.z, v.x, v.y, v.z, s.energy});
      }
    return table;
  }

  std::optional<TimeSpan> time_span(const Scene& scene, const ParameterValues& parameters) const override {
    const std::shared_ptr<const SimScene> sim = sim_scene(scene);
    return TimeSpan{sim->end_time, step_of(*sim, sim_setup(parameters))};
  }

  std::vector<PanelSeries> panel_series(const RenderRequest& request) const override {
    std::vector<PanelSeries> out;
    for (const bool gl : {false, true}) {
      const RememberedRuns r = remembered_runs(gl);
      if (r.key != run_key(request.scene, request.parameters)) continue;
      for (std::size_t i = 0; i < r.runs.size() && i < r.names.size(); ++i)
        out.push_back({std::string("energy, ") + (gl ? "gl " : "cpu ") + r.names[i], "J", r.runs[i]->energy});
    }
    return out;
  }

  /// CPU against GL: the pictures, and the largest distance between the two runs' particles.
  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    std::vector<Metric> out = image_difference_metrics(cpu, gl, "cpu_gl_", 2);
    const std::string key = run_key(request.scene, request.parameters);
    const RememberedRuns c = remembered_runs(false), g = remembered_runs(true);
    if (c.key == key && g.key == key && !c.runs.empty() && !g.runs.empty())
      out.push_back({"cpu_gl_position_max", position_error(c.runs[0]->state, g.runs[0]->state), "m"});
    return out;
  }

 private:
  /// Remembers the runs of a render (pipeline.h remember_runs), for the measures that follow it.
  static void remember(const RenderRequest& request,
                       const std::vector<std::shared_ptr<const Trajectory>>& runs, bool gl) {
    const SimSetup setup = sim_setup(request.parameters);
    const std::shared_ptr<const SimScene> scene = sim_scene(request.scene);
    RememberedRuns r{run_key(request.scene, request.parameters), runs, {}};
    for (const Pane& pane : panes_of(*scene, setup, 2)) r.names.push_back(integrator_name(pane.integrator));
    remember_runs(gl, std::move(r));
  }

  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_particles_module(const ModuleName& name) {
  return std::make_unique<ParticlesModule>(name);
}

}  // namespace gfxlab

// Module 13 — Implicit surfaces: the wiring between the framework and the student's functions.
#include <glad/gl.h>

#include <memory>
#include <string>

#include "contracts/implicit.h"
#include "gl/render_target.h"
#include "module_api/buffers.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"
#include "modules/13_implicit/gl.h"
#include "modules/13_implicit/pipeline.h"
#include "modules/13_implicit/scene.h"
#include "scene/objects.h"

namespace gfxlab {

namespace {

using namespace implicit;

class ImplicitModule final : public Module {
 public:
  ImplicitModule(const ModuleName& name, const ModuleName& shading) : shading_folder_(shading.folder()) {
    info_.name_from(name);
    info_.tasks = {
        {"13.1", 15, "signed distance functions: five shapes, placed, twisted, displaced; gradients"},
        {"13.2", 15, "CSG: union, intersection, difference, smooth union; exact or only a bound; the tree"},
        {"13.3", 25, "sphere tracing: the march, its tolerance, step limit and safety; soft shadows"},
        {"13.4", 30, "marching cubes: samples, crossings, the asymptotic decider, a closed mesh"},
        {"13.5", 15, "GL version: the distance functions, the tree and the march in GLSL"},
    };
    info_.parameters = {
        choice_parameter("method", method_names(), "sphere_trace",
                         "sphere_trace (13.3, 13.5) or marching_cubes (13.4: a mesh, drawn)"),
        number_parameter("tolerance", Parameter::Type::Float, 1e-7, 1, "0.0001",
                         "the march's hit tolerance (scene units)"),
        number_parameter("max_steps", Parameter::Type::Int, 1, 100000, "256", "the march's step limit"),
        number_parameter("safety", Parameter::Type::Float, 0, 1, "0",
                         "each step is safety * f (0: 1 / the scene's Lipschitz bound, never overstepping)"),
        bool_parameter("shadows", "true", "soft shadows towards each light (13.3)"),
        number_parameter("shadow_k", Parameter::Type::Float, 1, 128, "8", "the penumbra's hardness k"),
        number_parameter("resolution", Parameter::Type::Int, 4, 512, "48", "marching cubes' samples an axis"),
        number_parameter("slice", Parameter::Type::Float, 0, 1, "0.5",
                         "the slice view's plane: this fraction of the bounds along z"),
        choice_parameter("operation", operation_choices(), "scene",
                         "the tree's root operation: as the scene says, or union, intersection, difference, "
                         "smooth_union"),
        number_parameter("smoothness", Parameter::Type::Float, 0, 2, "0",
                         "every smooth union's k (0: as the scene says)"),
    };
    info_.buffers = {{"steps",
                      "the march's evaluations a pixel (counted), dark few to bright max_steps; "
                      "magenta at the step limit",
                      true, true},
                     {"slice",
                      "the field on the plane z = slice: outside blue, inside orange, iso-lines "
                      "every tenth of the bounds, the surface white",
                      true, false}};
    info_.quality_knob = "tolerance";
    info_.sweep_values = {"0.1", "0.01", "0.001", "0.0001", "0.00001"};
    info_.sweep_series = "max_steps";
    info_.sweep_series_values = {"32", "256"};
    info_.sweep_sets = {"shadows=false"};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "csg.json", dir + "torus.json", dir + "twisted.json", dir + "marching.json",
                    dir + "spheres.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const StagedScene staged = staged_scene(request.scene, request.parameters);
    const std::shared_ptr<const ImplicitScene>& scene = staged.scene;
    const ImplicitSettings& settings = staged.settings;
    if (!staged.edit.empty()) request.log.stage("tree edited: " + staged.edit);
    log_setup(*scene, settings, request.log);
    if (request.buffer && request.buffer->wants("slice")) {
      request.buffer->keep(slice_picture(*scene, settings, framebuffer.width(), framebuffer.height()));
      request.log.stage("slice view: the student's tree (13.2) on the plane z = " +
                        std::to_string(scene->lo.z + settings.slice * (scene->hi.z - scene->lo.z)));
    }
    if (settings.method == Method::MarchingCubes) {
      request.log.buffer("depth 24-bit for the mesh (the marching-cubes method only)");
      draw_mesh_cpu(request.scene, *scene, extract_mesh(*scene, settings, request.log), framebuffer,
                    request.log);
      return;
    }
    request.log.skip("depth buffer: none (sphere tracing finds each pixel's surface itself)");
    const PixelMarches marches = march_pixels(*scene, settings, scene_camera(request.scene),
                                              framebuffer.width(), framebuffer.height());
    log_marches(marches, settings, request.log);
    shade_marches_cpu(request.scene, *scene, settings, marches, framebuffer, request.log);
    if (request.buffer && request.buffer->wants("steps"))
      request.buffer->keep(steps_picture(marches.counted, marches.width, marches.height,
                                         settings.march.max_steps, &marches.results));
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const StagedScene staged = staged_scene(request.scene, request.parameters);
    const std::shared_ptr<const ImplicitScene>& scene = staged.scene;
    const ImplicitSettings& settings = staged.settings;
    if (!staged.edit.empty()) request.log.stage("tree edited: " + staged.edit);
    log_setup(*scene, settings, request.log);
    const int width = target.spec().width, height = target.spec().height;
    const GlFolders folders{info_.folder(), shading_folder_};
    if (settings.method == Method::MarchingCubes) {
      // The mesh needs a depth test; the scene's target has none (sphere tracing needs none).
      RenderTargetSpec spec = target.spec();
      spec.depth = true;
      request.log.buffer("depth 24-bit for the mesh (the marching-cubes method only)");
      const RenderTarget with_depth(spec);
      with_depth.bind();
      glClearColor(request.scene.background.r, request.scene.background.g, request.scene.background.b, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      draw_mesh_gl(request.scene, *scene, extract_mesh(*scene, settings, request.log), width, height, gl,
                   folders, request.log);
      with_depth.blit_color(target.framebuffer(), 0, 0, width, height);
      target.bind();
      return;
    }
    request.log.skip("depth buffer: none (sphere tracing finds each pixel's surface itself)");
    target.bind();
    draw_traced_gl(request.scene, *scene, settings, width, height, false, gl, folders, request.log);
    if (request.buffer && request.buffer->wants("steps")) {
      const RenderTarget steps(RenderTargetSpec{width, height});
      steps.bind();
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      StageLog quiet;
      draw_traced_gl(request.scene, *scene, settings, width, height, true, gl, folders, quiet);
      request.buffer->keep(steps.read_color());
      target.bind();
    }
  }

  /// CPU against GL: the pictures.
  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    (void)request;
    return image_difference_metrics(cpu, gl, "cpu_gl_", 2);
  }

 private:
  static void log_setup(const ImplicitScene& scene, const ImplicitSettings& settings, StageLog& log) {
    log.state("implicit scene: " + std::to_string(scene.tree.primitives.size()) + " primitives, " +
              std::to_string(scene.tree.nodes.size()) + " tree nodes, Lipschitz bound " +
              std::to_string(scene.lipschitz) + ", method " +
              (settings.method == Method::MarchingCubes ? "marching_cubes" : "sphere_trace"));
    if (settings.method == Method::SphereTrace)
      log.state(
          "march: tolerance " + std::to_string(settings.march.tolerance) + ", max_steps " +
          std::to_string(settings.march.max_steps) + ", safety " + std::to_string(settings.march.safety) +
          (settings.march.safety * scene.lipschitz > 1.0 + 1e-12 ? " (over 1 / L: it may overstep)" : ""));
    else
      log.skip("sphere tracing, soft shadows: not run (marching cubes draws a mesh)");
    for (const std::string& note : scene.notes) log.warn(note);
  }

  static void log_marches(const PixelMarches& m, const ImplicitSettings& settings, StageLog& log) {
    std::size_t reported = 0;
    for (std::size_t i = 0; i < m.results.size(); ++i)
      if (static_cast<std::uint32_t>(m.results[i].steps) != m.counted[i]) ++reported;
    log.stage("13.3 sphere_trace a pixel: " + std::to_string(m.results.size()) + " rays, " +
              std::to_string(m.evaluations) + " evaluations counted (" +
              std::to_string(static_cast<double>(m.evaluations) /
                             static_cast<double>(std::max<std::size_t>(m.results.size(), 1))) +
              " a ray, limit " + std::to_string(settings.march.max_steps) + "), " + std::to_string(m.ms) +
              " ms");
    if (reported > 0)
      log.warn(std::to_string(reported) + " rays report other steps than the evaluations counted");
  }

  ModuleInfo info_;
  std::string shading_folder_;  ///< module 05's folder: its lighting.glsl lights the GL version
};

}  // namespace

std::unique_ptr<Module> make_implicit_module(const ModuleName& name, const ModuleName& shading) {
  return std::make_unique<ImplicitModule>(name, shading);
}

}  // namespace gfxlab

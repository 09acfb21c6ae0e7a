// Module 12 — Bézier curves and patches: the wiring between the framework and the student's functions.
#include <memory>
#include <string>

#include "contracts/bezier.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"
#include "modules/12_bezier/pipeline.h"
#include "modules/12_bezier/scene.h"

namespace gfxlab {

namespace {

using namespace bezier;

class BezierModule final : public Module {
 public:
  BezierModule(const ModuleName& name, const ModuleName& shading) : shading_folder_(shading.folder()) {
    info_.name_from(name);
    info_.tasks = {
        {"12.1", 20, "curves: de Casteljau's evaluation, the hodograph, subdivision at t; degrees 1 to 30"},
        {"12.2", 20, "flattening: the flatness test, adaptive subdivision to a tolerance, uniform sampling"},
        {"12.3", 15,
         "patches: de Casteljau in u then v, the partial derivatives, the normal at degenerate corners"},
        {"12.4", 20,
         "tessellation: the uniform grid, edge rates, adaptive and crack-free between neighbours"},
        {"12.5", 15, "GL version: bicubic patches evaluated in a vertex shader, positions and normals"},
        {"12.6", 10, "point clouds: points equally spaced by arc length, not by parameter"},
    };
    info_.parameters = {
        choice_parameter("method", {"adaptive", "uniform"}, "adaptive",
                         "adaptive (12.2 flattening, 12.4 tessellation to the tolerance) or uniform"),
        number_parameter("tolerance", Parameter::Type::Float, 1e-5, 100, "0.01",
                         "the flatness tolerance: pixels (curves), scene units (patches)"),
        number_parameter("segments", Parameter::Type::Int, 0, 65536, "0",
                         "uniform flattening's segments a curve (0: edge_rate's count for the tolerance)"),
        number_parameter("rate", Parameter::Type::Int, 0, kMaxRate, "0",
                         "uniform tessellation's rate (0: each patch's edge_rate bound for the tolerance)"),
        bool_parameter("control_polygon", "true", "draw each curve's control polygon"),
        number_parameter("construction_t", Parameter::Type::Float, -1, 1, "-1",
                         "draw de Casteljau's construction at this t (-1: not drawn)"),
        number_parameter("construction_rounds", Parameter::Type::Int, -1, kMaxDegree, "-1",
                         "step through it: its first this many rounds (-1: every round, and C(t))"),
        bool_parameter("tree", "false", "draw the adaptive subdivision's leaves (their control polygons)"),
        choice_parameter("points", {"none", "parameter", "arc_length"}, "none",
                         "a point cloud on each curve: uniform in parameter, or by arc length (12.6)"),
        number_parameter("point_count", Parameter::Type::Int, 2, 10000, "24", "the point cloud's points"),
        number_parameter("move_point", Parameter::Type::Int, -1, 100000, "-1",
                         "the control point the sliders below move (the curves' in order, then the patches'; "
                         "-1: none)"),
        number_parameter("move_x", Parameter::Type::Float, -500, 500, "0",
                         "move it by x (pixels or scene units)"),
        number_parameter("move_y", Parameter::Type::Float, -500, 500, "0", "move it by y"),
        number_parameter("move_z", Parameter::Type::Float, -500, 500, "0", "move it by z (patches)"),
    };
    info_.buffers = {depth_buffer_view()};
    info_.quality_knob = "tolerance";
    info_.sweep_values = {"1", "0.25", "0.0625", "0.015625", "0.00390625"};
    info_.sweep_series = "method";
    info_.sweep_series_values = {"adaptive", "uniform"};
    info_.sweep_sets = {"control_polygon=false"};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "curves.json",    dir + "vase.json",        dir + "saddle.json",
                    dir + "degree_30.json", dir + "point_cloud.json", dir + "patch_grid.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const BezierSettings settings = bezier_settings(request.parameters);
    const std::shared_ptr<const BezierScene> scene = scene_of(request, settings);
    if (!scene->patches.empty())
      draw_patches_cpu(request.scene, *scene, tessellate_patches(*scene, settings, request.log), framebuffer,
                       request.log);
    else
      request.log.skip("patches: none in the scene (no tessellation, no lighting, no depth buffer)");
    if (!scene->curves.empty())
      draw_curves_cpu(
          draw_curves(*scene, settings,
                      curve_placement(request.scene, framebuffer.width(), framebuffer.height()), request.log),
          framebuffer);
    log_notes(*scene, request.log);
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const BezierSettings settings = bezier_settings(request.parameters);
    const std::shared_ptr<const BezierScene> scene = scene_of(request, settings);
    target.bind();
    const int width = target.spec().width, height = target.spec().height;
    if (!scene->patches.empty()) {
      const std::vector<PatchMesh> meshes = settings.method == Method::Adaptive
                                                ? tessellate_patches(*scene, settings, request.log)
                                                : std::vector<PatchMesh>{};
      draw_patches_gl(request.scene, *scene, settings, meshes, width, height, gl, info_.folder(),
                      shading_folder_, request.log);
    } else {
      request.log.skip("patches: none in the scene (no bezier_patch.vert, no lighting, no depth test)");
    }
    if (!scene->curves.empty())
      draw_curves_gl(
          draw_curves(*scene, settings, curve_placement(request.scene, width, height), request.log), width,
          height, gl, info_.folder(), request.log);
    log_notes(*scene, request.log);
  }

  /// CPU against GL: the pictures.
  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    (void)request;
    return image_difference_metrics(cpu, gl, "cpu_gl_", 2);
  }

 private:
  /// The scene's sections, with a control point moved when the settings say so.
  static std::shared_ptr<const BezierScene> scene_of(const RenderRequest& request,
                                                     const BezierSettings& settings) {
    const std::shared_ptr<const BezierScene> scene = bezier_scene(request.scene);
    if (settings.move_point < 0) return scene;
    request.log.stage("control point " + std::to_string(settings.move_point) + " moved by (" +
                      std::to_string(settings.move_by.x) + ", " + std::to_string(settings.move_by.y) + ", " +
                      std::to_string(settings.move_by.z) + ")");
    return std::make_shared<const BezierScene>(with_point_moved(*scene, settings));
  }

  static void log_notes(const BezierScene& scene, StageLog& log) {
    for (const std::string& note : scene.notes) log.stage(note);
  }

  ModuleInfo info_;
  std::string shading_folder_;  ///< module 05's folder: its lighting.glsl lights the GL version's patches
};

}  // namespace

std::unique_ptr<Module> make_bezier_module(const ModuleName& name, const ModuleName& shading) {
  return std::make_unique<BezierModule>(name, shading);
}

}  // namespace gfxlab

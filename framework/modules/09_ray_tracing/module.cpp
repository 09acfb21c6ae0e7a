// Module 09 — Ray tracing and spatial acceleration: the wiring between the framework and the
// student's functions and shader.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "contracts/ray_tracing.h"
#include "core/recent_cache.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"
#include "modules/09_ray_tracing/gl.h"
#include "modules/09_ray_tracing/pipeline.h"

namespace gfxlab {

namespace {

using namespace ray_tracing;

const char* kNodesBuffer = "nodes_visited";

/// For --verbose: the stages the scene needs and those it leaves out.
void log_needs(const TracedScene& scene, const RayTracingSetup& setup, StageLog& log) {
  bool shadows = false, mirrors = false;
  for (const Light& light : scene.lights) shadows = shadows || light.type != LightType::Ambient;
  for (const RtMaterial& m : scene.materials) mirrors = mirrors || m.reflectivity > 0.0f;
  log.stage("scene: " + std::to_string(scene.triangles.size()) + " triangles, " +
            std::to_string(scene.spheres.size()) + " spheres, " + std::to_string(scene.planes.size()) +
            " planes" + (scene.generated.empty() ? "" : " (generated: " + scene.generated + ")") + ", " +
            (setup.watertight ? "watertight" : "Moller-Trumbore") + " triangle test");
  if (shadows)
    log.stage("shadow rays: towards " + std::to_string(scene.lights.size()) + " light(s), guard " +
              (setup.trace.guard == SelfIntersection::Offset ? "offset"
               : setup.trace.guard == SelfIntersection::TMin ? "t_min"
                                                             : "none") +
              ", epsilon " + std::to_string(scene.epsilon));
  else
    log.skip("shadow rays: none (the scene has no light that casts them)");
  if (mirrors && setup.trace.max_depth > 0)
    log.stage("reflection rays: up to " + std::to_string(setup.trace.max_depth) + " bounces");
  else
    log.skip(mirrors ? "reflection rays: none (max_depth = 0)"
                     : "reflection rays: none (no reflective material)");
}

class RayTracingModule final : public Module {
 public:
  explicit RayTracingModule(const ModuleName& name) {
    info_.name_from(name);
    info_.tasks = {
        {"09.1", 10, "camera rays through pixel centres, perspective and orthographic"},
        {"09.2", 20,
         "ray-plane, ray-sphere (the stable quadratic), ray-triangle (Moller-Trumbore and watertight)"},
        {"09.3", 15, "BVH build: median split and binned SAH, flattened depth first"},
        {"09.4", 15, "BVH traversal: the slab test, nearest hit near child first, any hit"},
        {"09.5", 10, "k-d tree: binned SAH build and front-to-back traversal"},
        {"09.6", 10, "Whitted ray tracing: shadow rays with a self-intersection guard, mirrors to a depth"},
        {"09.7", 20, "GL version: the traversal and shading in a fragment shader, from buffer textures"},
    };
    info_.parameters = {
        choice_parameter("accel", {"none", "bvh_median", "bvh_sah", "kdtree_sah"}, "bvh_sah",
                         "the acceleration structure (none: every triangle for every ray)"),
        choice_parameter("triangles", {"1000", "10000", "100000", "1000000"}, "1000",
                         "a generated mesh's triangle count (scenes with ray_tracing.generated)"),
        choice_parameter("triangle_test", {"watertight", "moller_trumbore"}, "watertight",
                         "the ray-triangle test (09.2)"),
        number_parameter("max_depth", Parameter::Type::Int, 0, 16, "4",
                         "mirror bounces after the camera ray"),
        choice_parameter("guard", {"offset", "t_min", "none"}, "offset",
                         "how secondary rays avoid their own surface (none shows the acne)"),
        number_parameter("bins", Parameter::Type::Int, 2, 64, "16", "SAH bins along each axis (BVH)"),
        number_parameter("max_leaf", Parameter::Type::Int, 1, 16, "4", "primitives a BVH leaf may hold"),
        bool_parameter("checked_reads", "false",
                       "GL: every buffer read bounds-checked (magenta where one fell outside its buffer)"),
    };
    info_.quality_knob = "triangles";
    info_.sweep_series = "accel";
    info_.buffers = {
        {kNodesBuffer,
         "boxes tested for each pixel (its camera ray and the shadow and mirror rays it spawns): black none, "
         "the ramp up to the most in the image (what the acceleration structure costs where)"}};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "cornell_box.json",   dir + "whitted_spheres.json", dir + "torus_knot.json",
                    dir + "triangle_soup.json", dir + "mirror_corridor.json", dir + "far_from_origin.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const RayTracingSetup setup = ray_tracing_setup(request.parameters);
    const std::shared_ptr<const TracedScene> scene = traced_scene(request.scene, setup.triangles);
    log_needs(*scene, setup, request.log);
    const std::shared_ptr<const Accelerator> accel = cached_accelerator(scene, setup);
    (accel->kind == Accel::None ? request.log.skip(accel->describe) : request.log.stage(accel->describe));
    const CpuTrace trace = render_traced_cpu(*scene, *accel, setup, framebuffer, request.log);
    if (request.buffer && request.buffer->wants(kNodesBuffer))
      request.buffer->keep(nodes_picture(trace.nodes, framebuffer.width(), framebuffer.height()));
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const RayTracingSetup setup = ray_tracing_setup(request.parameters);
    const std::shared_ptr<const TracedScene> scene = traced_scene(request.scene, setup.triangles);
    log_needs(*scene, setup, request.log);
    const int width = target.spec().width, height = target.spec().height;
    const GlTraceInput input = gl_trace_input(scene, setup, request.log);
    draw_gl(*scene, input, setup, width, height, false, gl, info_.folder(), request.log);
    if (request.buffer && request.buffer->wants(kNodesBuffer)) {
      request.buffer->keep(gl_nodes_picture(*scene, input, setup, width, height, gl, info_.folder()));
      target.bind();
    }
  }

  /// CPU against GL: pixels more than 2 steps apart, the largest difference, the mean.
  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    (void)request;
    return image_difference_metrics(cpu, gl, "cpu_gl_", 2);
  }

 private:
  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_ray_tracing_module(const ModuleName& name) {
  return std::make_unique<RayTracingModule>(name);
}

}  // namespace gfxlab

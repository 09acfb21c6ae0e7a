// Module 03 — Barycentric interpolation: the wiring between the framework and the student's functions.
#include <glad/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "contracts/barycentrics.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"
#include "modules/03_barycentrics/pipeline.h"

namespace gfxlab {

namespace {

using barycentrics::ClipScene;
using barycentrics::Interpolation;

Interpolation mode_of(const RenderRequest& request) {
  return barycentrics::interpolation_from_name(request.parameters.text("interpolation"));
}

bool is_drawn(const Image& image, int x, int y, const Color& background) {
  for (int k = 0; k < 4; ++k)
    if (quantize_channel(image.at(x, y)[k]) != quantize_channel(background[k])) return true;
  return false;
}

/// The barycentrics buffer view's scene: every triangle's corners coloured red, green and blue, so
/// each pixel shows its weights (l0, l1, l2) as RGB, interpolated as the chosen mode interpolates
/// (a clipped triangle's new corners get their weights from the clipper).
ClipScene with_corner_colours(ClipScene scene) {
  static constexpr std::array<Color, 3> kCorner = {Color(1, 0, 0, 1), Color(0, 1, 0, 1), Color(0, 0, 1, 1)};
  for (std::size_t i = 0; i < scene.vertices.size(); ++i) scene.vertices[i].color = kCorner[i % 3];
  return scene;
}

int max_viewport_dims() {
  GLint dims[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  return std::min(dims[0], dims[1]);
}

class BarycentricsModule final : public Module {
 public:
  explicit BarycentricsModule(const ModuleName& name) {
    info_.name_from(name);
    info_.pixel_grid = true;
    info_.tasks = {
        {"03.1", 20, "barycentric coordinates from the edge functions (area ratios)"},
        {"03.2", 15, "colour interpolation across the triangle, either winding"},
        {"03.3", 20, "perspective-correct interpolation (a / w and 1 / w linear in the window)"},
        {"03.4", 25, "Sutherland-Hodgman clipping against the near and far planes in clip space"},
        {"03.5", 20, "GL version: one interleaved vertex buffer of clip-space vertices, glDrawArrays"},
    };
    info_.parameters = {
        choice_parameter("interpolation", names_of(barycentrics::kInterpolationNames),
                         name_of(barycentrics::kInterpolationNames, Interpolation::Perspective),
                         "how attributes are interpolated: perspective-correct (GLSL smooth) or "
                         "linear in the window (GLSL noperspective)")};
    info_.quality_knob = "interpolation";
    info_.buffers = {{"barycentrics",
                      "each pixel's barycentric weights (l0, l1, l2) as red, green and blue: every "
                      "triangle drawn again with its corners pure red, green and blue"}};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "rgb_triangle.json", dir + "perspective_plane.json", dir + "near_clip.json",
                    dir + "torus.json", dir + "stability.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const Interpolation mode = mode_of(request);
    const ClipScene scene =
        barycentrics::clip_scene(request.scene, request.width, request.height, request.log);
    const std::vector<WindowTriangle> triangles =
        barycentrics::window_triangles(scene, mode, &barycentrics::clip_polygon);
    request.log.stage("cpu clipping (03.4 clip_polygon): " + std::to_string(scene.triangle_count()) +
                      " triangles against near and far -> " + std::to_string(triangles.size()) +
                      " window triangles");
    request.log.stage(std::string("cpu interpolated triangles (03.1-03.3): ") +
                      (mode == Interpolation::Perspective ? "perspective-correct" : "screen-space") +
                      ", one sample per pixel, 8 sub-pixel bits, no depth test");
    for (const WindowTriangle& triangle : triangles) barycentrics::draw_triangle(triangle, mode, framebuffer);
    if (request.buffer && request.buffer->wants("barycentrics")) {
      Framebuffer weights(request.width, request.height, false, Color(0, 0, 0, 1));
      for (const WindowTriangle& triangle :
           barycentrics::window_triangles(with_corner_colours(scene), mode, &barycentrics::clip_polygon))
        barycentrics::draw_triangle(triangle, mode, weights);
      request.buffer->keep(std::move(weights.color));
    }
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const Interpolation mode = mode_of(request);
    const int width = target.spec().width, height = target.spec().height;
    const ClipScene scene =
        barycentrics::clip_scene(request.scene, width, height, request.log, max_viewport_dims());
    const std::string qualifier = mode == Interpolation::Perspective ? "smooth" : "noperspective";
    ShaderProgram& program =
        gl.program(shader_file(info_.folder(), "interpolation.vert"),
                   shader_file(info_.folder(), "interpolation.frag"), {{"INTERPOLATION", qualifier}});
    program.use();
    // Module 03 draws in scene order, as the CPU version does; the z-buffer is module 04's.
    glDisable(GL_DEPTH_TEST);
    request.log.state("gl depth test: off (triangles drawn in scene order; the z-buffer is module 04)");
    const PipelineViewport& vp = scene.viewport;
    glViewport(vp.x, vp.y, vp.width, vp.height);
    request.log.stage("gl glDrawArrays(GL_TRIANGLES): " + std::to_string(scene.triangle_count()) +
                      " unclipped clip-space triangles (GL clips them), program interpolation.vert + "
                      "interpolation.frag (" +
                      qualifier + ")");
    barycentrics::draw_clip_triangles_gl(scene.vertices);
    if (request.buffer && request.buffer->wants("barycentrics")) {
      RenderTarget weights(RenderTargetSpec{width, height, false});
      weights.bind();
      glViewport(vp.x, vp.y, vp.width, vp.height);
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      barycentrics::draw_clip_triangles_gl(with_corner_colours(scene).vertices);
      request.buffer->keep(weights.read_color());
      target.bind();
    }
    glUseProgram(0);
    glBindVertexArray(0);
    glViewport(0, 0, width, height);
  }

  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    const Color& bg = request.scene.background;
    double coverage = 0, over_one = 0, over_two = 0, largest = 0;
    for (int y = 0; y < cpu.height(); ++y)
      for (int x = 0; x < cpu.width(); ++x) {
        coverage += is_drawn(cpu, x, y, bg) != is_drawn(gl, x, y, bg) ? 1 : 0;
        int worst = 0;
        for (int k = 0; k < 4; ++k)
          worst = std::max(worst, std::abs(int{quantize_channel(cpu.at(x, y)[k])} -
                                           int{quantize_channel(gl.at(x, y)[k])}));
        over_one += worst > 1 ? 1 : 0;
        over_two += worst > 2 ? 1 : 0;
        largest = std::max(largest, static_cast<double>(worst));
      }
    return {{"coverage_mismatch_vs_gl", coverage, "pixels"},
            {"pixels_over_one_step_vs_gl", over_one, "pixels"},
            {"pixels_over_two_steps_vs_gl", over_two, "pixels"},
            {"max_channel_difference_vs_gl", largest, "8-bit steps"}};
  }

 private:
  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_barycentrics_module(const ModuleName& name) {
  return std::make_unique<BarycentricsModule>(name);
}

}  // namespace gfxlab

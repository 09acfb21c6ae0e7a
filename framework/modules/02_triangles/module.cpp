// Module 02 — Triangle rasterization: the wiring between the framework and the student's functions.
#include <glad/gl.h>

#include <cmath>
#include <string>

#include "contracts/triangles.h"
#include "geometry/sample_pattern.h"
#include "gl/render_target.h"
#include "image/sample_buffer.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"
#include "modules/02_triangles/scene.h"

namespace gfxlab {

namespace {

using triangles::PreparedTriangles;

int samples_of(const RenderRequest& request) {
  return std::stoi(request.parameters.text("samples"));
}

bool is_drawn(const Image& image, int x, int y, const Color& background) {
  for (int k = 0; k < 4; ++k)
    if (quantize_channel(image.at(x, y)[k]) != quantize_channel(background[k])) return true;
  return false;
}

class TrianglesModule final : public Module {
 public:
  explicit TrianglesModule(const ModuleName& name) {
    info_.name_from(name);
    info_.pixel_grid = true;
    info_.tasks = {
        {"02.1", 20, "edge functions and the inside test, either winding"},
        {"02.2", 25, "bounding-box traversal clipped to the framebuffer, incremental edge values"},
        {"02.3", 25, "llvmpipe's tie rule on 8-bit sub-pixel fixed point: shared edges drawn exactly once"},
        {"02.4", 15, "supersampling at 1, 4 and 16 samples per pixel with a box resolve"},
        {"02.5", 15, "GL version: indexed vertex buffers and glDrawElements"},
    };
    info_.parameters = {choice_parameter(
        "samples", {"1", "4", "16"}, "1",
        "samples per pixel (GL: 4 = 4x MSAA, 16 = 4x MSAA at twice the size box-filtered 2x2)")};
    info_.quality_knob = "samples";
    info_.buffers = {{"coverage",
                      "the samples of each pixel your rasterizer covers (02.1-02.4), as a share: none black, "
                      "1 of N dark blue ... all N yellow. CPU only: GL's coverage masks stay inside its "
                      "multisample buffer",
                      true, false}};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "basic.json",        dir + "fan.json",     dir + "grid.json",
                    dir + "axis_aligned.json", dir + "slivers.json", dir + "big.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const int samples = samples_of(request);
    const PreparedTriangles prepared = prepare(request);
    const SamplePattern pattern = sample_pattern(samples);
    SampleBuffer buffer(request.width, request.height, samples, request.scene.background);
    request.log.buffer("cpu sample buffer RGBA32F " + std::to_string(request.width) + "x" +
                       std::to_string(request.height) + ", " + std::to_string(samples) + " per pixel");
    if (framebuffer.write_log()) {
      buffer.record_into(framebuffer.write_log());
      request.log.state("cpu sample writes: recorded in order (step-through), then the resolve's pixels");
    }
    const std::size_t count = prepared.mesh.triangle_count();
    request.log.stage("cpu triangle rasterization: " + std::to_string(count) + " triangles, " +
                      std::to_string(samples) + " sample(s) per pixel, 8 sub-pixel bits");
    for (std::size_t t = 0; t < count; ++t) {
      const triangles::FixedTriangle triangle =
          triangles::fixed_triangle(prepared.mesh, t, prepared.viewport);
      // Flat shading with GL's provoking vertex: the last corner's colour.
      const Color color = prepared.mesh.vertices[prepared.mesh.indices[3 * t + 2]].color;
      const triangles::TriangleSetup setup =
          triangles::setup_triangle(triangle, request.width, request.height);
      triangles::draw_triangle(setup, pattern, color, buffer);
    }
    request.log.stage("cpu box resolve: " + std::to_string(samples) + " sample(s) per pixel");
    triangles::resolve(buffer, framebuffer);
    if (request.buffer && request.buffer->wants("coverage")) request.buffer->keep(coverage_picture(request));
  }

  /// The coverage buffer view: every triangle drawn again by the student's 02.1-02.4 in white into a
  /// black sample buffer, and each pixel's share of covered samples through the ramp (none: black).
  Image coverage_picture(const RenderRequest& request) const {
    const int samples = samples_of(request);
    const PreparedTriangles prepared = prepare(request);
    const SamplePattern pattern = sample_pattern(samples);
    SampleBuffer covered(request.width, request.height, samples, Color(0, 0, 0, 1));
    for (std::size_t t = 0; t < prepared.mesh.triangle_count(); ++t) {
      const triangles::TriangleSetup setup = triangles::setup_triangle(
          triangles::fixed_triangle(prepared.mesh, t, prepared.viewport), request.width, request.height);
      triangles::draw_triangle(setup, pattern, Color(1, 1, 1, 1), covered);
    }
    Image picture(request.width, request.height, Color(0, 0, 0, 1));
    for (int y = 0; y < request.height; ++y)
      for (int x = 0; x < request.width; ++x) {
        int count = 0;
        for (int s = 0; s < samples; ++s) count += covered.at(x, y, s).r > 0.5f;
        if (count > 0)
          picture.at(x, y) = ramp_colour(static_cast<float>(count) / static_cast<float>(samples));
      }
    request.log.stage(
        "cpu coverage view: the triangles drawn again, white on black, samples counted per pixel");
    return picture;
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const PreparedTriangles prepared = prepare(request);
    ShaderProgram& program = gl.program(shader_file(info_.folder(), "triangles.vert"),
                                        shader_file(info_.folder(), "triangles.frag"));
    program.use();
    // The same clip coordinates, mapped by the pipeline viewport of the target's own size: for a
    // target of twice the size, exactly twice the window coordinates.
    GLint max_dims[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_dims);
    const PipelineViewport vp =
        pipeline_viewport(target.spec().width, target.spec().height, DepthRange::MinusOneToOne,
                          std::min(max_dims[0], max_dims[1]));
    glViewport(vp.x, vp.y, vp.width, vp.height);
    std::vector<glm::vec2> positions;
    std::vector<Color> colors;
    positions.reserve(prepared.mesh.vertices.size());
    colors.reserve(prepared.mesh.vertices.size());
    for (const ClipVertex& v : prepared.mesh.vertices) {
      positions.emplace_back(v.position.x, v.position.y);
      colors.push_back(v.color);
    }
    request.log.stage("gl glDrawElements(GL_TRIANGLES): " + std::to_string(prepared.mesh.triangle_count()) +
                      " triangles, program triangles.vert + triangles.frag (flat colour)");
    triangles::draw_triangles_gl(positions, colors, prepared.mesh.indices);
    glUseProgram(0);
    glBindVertexArray(0);
    glViewport(0, 0, target.spec().width, target.spec().height);
  }

  TargetLayout gl_target(const RenderRequest& request) const override {
    switch (samples_of(request)) {
      case 4:
        return {4, 1};
      case 16:
        return {4, 2};
      default:
        return {1, 1};
    }
  }

  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    const Color& bg = request.scene.background;
    double coverage = 0, over_one_step = 0, largest = 0;
    for (int y = 0; y < cpu.height(); ++y)
      for (int x = 0; x < cpu.width(); ++x) {
        coverage += is_drawn(cpu, x, y, bg) != is_drawn(gl, x, y, bg) ? 1 : 0;
        int worst = 0;
        for (int k = 0; k < 4; ++k)
          worst = std::max(worst, std::abs(int{quantize_channel(cpu.at(x, y)[k])} -
                                           int{quantize_channel(gl.at(x, y)[k])}));
        over_one_step += worst > 1 ? 1 : 0;
        largest = std::max(largest, static_cast<double>(worst));
      }
    return {{"coverage_mismatch_vs_gl", coverage, "pixels"},
            {"pixels_over_one_step_vs_gl", over_one_step, "pixels"},
            {"max_channel_difference_vs_gl", largest, "8-bit steps"}};
  }

 private:
  static PreparedTriangles prepare(const RenderRequest& request) {
    return triangles::prepare_triangles(request.scene.triangles, request.scene.file, request.width,
                                        request.height, request.log);
  }

  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_triangles_module(const ModuleName& name) {
  return std::make_unique<TrianglesModule>(name);
}

}  // namespace gfxlab

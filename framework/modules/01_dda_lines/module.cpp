// Module 01 — DDA lines: the wiring between the framework and the student's functions.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "contracts/dda_lines.h"
#include "geometry/clip.h"
#include "geometry/fixed_point.h"
#include "geometry/pipeline.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"
#include "modules/01_dda_lines/viewport.h"

namespace gfxlab {

namespace {

/// The scene's lines as both versions draw them: non-finite lines dropped with a warning that
/// names them, endpoints snapped to the sub-pixel grid.
std::vector<Line> prepared_lines(const Scene& scene, StageLog& log) {
  std::vector<Line> lines;
  lines.reserve(scene.lines.size());
  for (std::size_t i = 0; i < scene.lines.size(); ++i) {
    Line line = scene.lines[i];
    if (!is_finite(line)) {
      log.warn(scene.file + ": lines[" + std::to_string(i) + "] skipped: an endpoint is not a finite number");
      continue;
    }
    for (LineVertex* v : {&line.start, &line.end})
      v->position = glm::vec2(snap_to_subpixel_grid(v->position.x), snap_to_subpixel_grid(v->position.y));
    lines.push_back(line);
  }
  return lines;
}

/// Distance from point p to the segment ab.
double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

bool is_drawn(const Image& image, int x, int y, const Color& background) {
  for (int k = 0; k < 4; ++k)
    if (quantize_channel(image.at(x, y)[k]) != quantize_channel(background[k])) return true;
  return false;
}

/// Largest and mean distance of drawn pixel centres from the nearest ideal line.
std::pair<double, double> distance_from_ideal(const Image& image, const Color& background,
                                              const std::vector<Line>& lines) {
  double largest = 0, sum = 0;
  std::size_t count = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (!is_drawn(image, x, y, background)) continue;
      const glm::dvec2 centre(x + 0.5, y + 0.5);
      double nearest = std::numeric_limits<double>::infinity();
      for (const Line& line : lines)
        nearest = std::min(nearest, distance_to_segment(centre, line.start.position, line.end.position));
      if (!std::isfinite(nearest)) continue;
      largest = std::max(largest, nearest);
      sum += nearest;
      ++count;
    }
  }
  return {largest, count > 0 ? sum / static_cast<double>(count) : 0.0};
}

class DdaLinesModule final : public Module {
 public:
  explicit DdaLinesModule(const ModuleName& name) {
    info_.name_from(name);
    info_.pixel_grid = true;
    info_.tasks = {
        {"01.1", 25, "DDA for lines of any slope and direction, colours interpolated"},
        {"01.2", 25, "Bresenham's integer algorithm, same contract"},
        {"01.3", 30, "GL's diamond-exit rule, pixel for pixel as llvmpipe draws it"},
        {"01.4", 20, "GL version: the lines in a vertex buffer, drawn with GL_LINES"},
    };
    info_.parameters = {
        choice_parameter("algorithm", {"dda", "bresenham", "diamond"}, "dda",
                         "the CPU line algorithm (the GL version always uses GL's own rule)")};
    info_.quality_knob = "algorithm";
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "octants.json", dir + "solid.json",   dir + "interpolated.json",
                    dir + "star.json",    dir + "clipped.json", dir + "subpixel.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const std::string algorithm = request.parameters.text("algorithm");
    const std::vector<Line> lines = prepared_lines(request.scene, request.log);
    auto draw = algorithm == "dda"         ? &dda_lines::draw_line_dda
                : algorithm == "bresenham" ? &dda_lines::draw_line_bresenham
                                           : &dda_lines::draw_line_diamond_exit;
    request.log.stage("cpu line rasterization: " + algorithm + " (" + std::to_string(lines.size()) +
                      " lines)");
    for (const Line& line : lines) draw(line, framebuffer);
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const std::vector<Line> lines = gl_lines(request);
    ShaderProgram& program =
        gl.program(shader_file(info_.folder(), "lines.vert"), shader_file(info_.folder(), "lines.frag"));
    program.use();
    // A viewport in which GL sees exactly the CPU's endpoints (see dda_lines_viewport.h).
    GLint max_dims[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_dims);
    const LineViewport vp =
        line_viewport(target.spec().width, target.spec().height, std::min(max_dims[0], max_dims[1]));
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glUniform2f(program.uniform("u_window_to_ndc_scale"), vp.scale[0], vp.scale[1]);
    glUniform2f(program.uniform("u_window_to_ndc_offset"), vp.offset[0], vp.offset[1]);
    request.log.stage("gl GL_LINES: " + std::to_string(lines.size()) +
                      " lines, program lines.vert + lines.frag");
    dda_lines::draw_lines_gl(lines);
    glUseProgram(0);
    glViewport(0, 0, target.spec().width, target.spec().height);
  }

  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    StageLog quiet;
    const std::vector<Line> lines = prepared_lines(request.scene, quiet);
    const Color& bg = request.scene.background;
    const auto [cpu_max, cpu_mean] = distance_from_ideal(cpu, bg, lines);
    const auto [gl_max, gl_mean] = distance_from_ideal(gl, bg, lines);
    double mismatch = 0;
    for (int y = 0; y < cpu.height(); ++y)
      for (int x = 0; x < cpu.width(); ++x)
        mismatch += is_drawn(cpu, x, y, bg) != is_drawn(gl, x, y, bg) ? 1 : 0;
    return {{"cpu_max_distance", cpu_max, "px"},
            {"cpu_mean_distance", cpu_mean, "px"},
            {"gl_max_distance", gl_max, "px"},
            {"gl_mean_distance", gl_mean, "px"},
            {"coverage_mismatch_vs_gl", mismatch, "pixels"}};
  }

 private:
  /// The lines for GL: as for the CPU, then cut to the guard band (llvmpipe's fixed-point line setup
  /// overflows for coordinates beyond about 2^23 pixels; lines inside the band are unchanged).
  static std::vector<Line> gl_lines(const RenderRequest& request) {
    std::vector<Line> lines;
    const Rect band = guard_band(request.width, request.height);
    for (const Line& line : prepared_lines(request.scene, request.log))
      if (auto clipped = clip_line(line, band)) lines.push_back(*clipped);
    return lines;
  }

  ModuleInfo info_;
};

}  // namespace

LineViewport line_viewport(int width, int height, int max_size) {
  // The same viewport the triangle modules use (geometry/pipeline.h), with the shader's window -> NDC
  // constants.
  const PipelineViewport pipeline = pipeline_viewport(width, height, DepthRange::MinusOneToOne, max_size);
  LineViewport vp;
  vp.width = pipeline.width;
  vp.height = pipeline.height;
  vp.x = pipeline.x;
  vp.y = pipeline.y;
  vp.scale[0] = 2.0f / static_cast<float>(vp.width);
  vp.scale[1] = 2.0f / static_cast<float>(vp.height);
  vp.offset[0] = -2.0f * static_cast<float>(vp.x) / static_cast<float>(vp.width) - 1.0f;
  vp.offset[1] = -2.0f * static_cast<float>(vp.y) / static_cast<float>(vp.height) - 1.0f;
  return vp;
}

std::unique_ptr<Module> make_dda_lines_module(const ModuleName& name) {
  return std::make_unique<DdaLinesModule>(name);
}

}  // namespace gfxlab

// Module 04 — Z-buffer: the wiring between the framework and the student's functions.
#include <glad/gl.h>

#include <algorithm>
#include <cstddef>

#include "contracts/barycentrics.h"
#include "contracts/zbuffer.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"
#include "modules/04_zbuffer/pipeline.h"

namespace gfxlab {

namespace {

using namespace zbuffer;

/// The scene triangles in the painter's order: the order of each one's first clipped piece in
/// painters_order (triangles wholly clipped away are left out; GL would clip them anyway).
std::vector<std::uint32_t> painter_indices(const PreparedScene& prepared, bool reversed) {
  std::vector<std::uint32_t> indices;
  std::vector<bool> placed(prepared.mesh.triangle_count(), false);
  for (std::size_t i : painters_order(prepared.triangles, reversed)) {
    if (i >= prepared.triangles.size()) continue;  // a bad index from the student's order
    const std::size_t s = prepared.triangles[i].source;
    if (placed[s]) continue;
    placed[s] = true;
    for (int k = 0; k < 3; ++k) indices.push_back(prepared.mesh.indices[3 * s + k]);
  }
  return indices;
}

/// Draws `indices` of `vertices` (clip space) with the bound program: one interleaved buffer of ClipVertex
/// (attribute 0 the position, 1 the colour) and an element buffer.
void draw_indexed(const std::vector<ClipVertex>& vertices, const std::vector<std::uint32_t>& indices) {
  if (indices.empty()) return;
  GLuint vao = 0, buffers[2] = {0, 0};
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(ClipVertex)),
               vertices.data(), GL_STREAM_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STREAM_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(ClipVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(ClipVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(ClipVertex, color)));
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDeleteBuffers(2, buffers);
  glDeleteVertexArrays(1, &vao);
}

/// The `compare` parameter's choices: "nearer" and "nearer_or_equal" (which follow the depth format),
/// then every comparison by name.
std::vector<std::string> compare_choices() {
  std::vector<std::string> out = {"nearer", "nearer_or_equal"};
  for (const std::string& name : names_of(kDepthCompareNames)) out.push_back(name);
  return out;
}

std::string compare_name(DepthCompare compare) {
  return name_of(kDepthCompareNames, compare);
}

void log_geometry(const RenderRequest& request, const PreparedScene& prepared, std::size_t window_triangles) {
  request.log.stage("cpu vertex stage: " + std::to_string(prepared.mesh.triangle_count()) +
                    " triangles; near/far clipping (03.4 clip_polygon): " + std::to_string(window_triangles) +
                    " window triangles");
}

class ZbufferModule final : public Module {
 public:
  explicit ZbufferModule(const ModuleName& name) {
    info_.name_from(name);
    info_.pixel_grid = true;
    info_.tasks = {
        {"04.1", 40, "the depth test, and triangles drawn through the z-buffer (early depth test)"},
        {"04.2", 5, "the depth clear: the far value of each format"},
        {"04.3", 15, "the painter's algorithm: back-to-front order by mean depth"},
        {"04.4", 20, "depth formats: 16- and 24-bit fixed point, 32-bit float, reversed-Z float"},
        {"04.5", 20, "GL version: depth test, comparison, write mask, clear and clip control"},
    };
    info_.parameters = {
        choice_parameter(
            "depth_format", names_of(kDepthFormatNames), depth_format_name(DepthFormat::Unorm24),
            "how the depth buffer stores depth (GL: the depth attachment's format; reversed_float32 also "
            "reverses the projection and uses zero-to-one clip space)"),
        choice_parameter(
            "method", {"zbuffer", "painter"}, "zbuffer",
            "hidden surfaces by the z-buffer, or by the painter's algorithm (back to front, no depth test)"),
        choice_parameter("compare", compare_choices(), "nearer",
                         "the depth test (nearer: less, or greater for reversed Z)"),
        bool_parameter("depth_write", "true", "store passing fragments' depth (glDepthMask)"),
    };
    info_.quality_knob = "depth_format";
    info_.buffers = {depth_buffer_view()};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "interpenetrating.json", dir + "cyclic.json",       dir + "coplanar_1e1.json",
                    dir + "coplanar_1e3.json",     dir + "coplanar_1e6.json", dir + "far_range.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const DepthSetup setup = depth_setup(request.parameters);
    if (setup.painter) {
      const PreparedScene prepared = prepare_scene(request.scene, request.width, request.height, setup,
                                                   &barycentrics::clip_polygon, request.log);
      log_geometry(request, prepared, prepared.triangles.size());
      request.log.stage("cpu painter's algorithm (04.3): back to front, no depth test");
      for (std::size_t i : painters_order(prepared.triangles, setup.reversed))
        if (i < prepared.triangles.size())
          barycentrics::draw_triangle(prepared.triangles[i], barycentrics::Interpolation::Perspective,
                                      framebuffer);
      return;
    }
    if (!framebuffer.depth) framebuffer.depth.emplace(framebuffer.width(), framebuffer.height());
    DepthBuffer& depth = *framebuffer.depth;
    clear_depth(depth, setup.state.format);
    // Each window triangle is drawn as soon as the pipeline makes it: nothing is stored per triangle.
    std::size_t drawn = 0;
    const PreparedScene prepared =
        prepare_scene(request.scene, request.width, request.height, setup, &barycentrics::clip_polygon,
                      request.log, [&](const WindowTriangle& triangle) {
                        draw_triangle(triangle, setup.state, framebuffer, depth);
                        ++drawn;
                      });
    log_geometry(request, prepared, drawn);
    request.log.stage(std::string("cpu z-buffer (04.1): ") + depth_format_name(setup.state.format) + ", " +
                      compare_name(setup.state.compare) + (setup.state.write ? "" : ", no depth writes"));
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const DepthSetup setup = depth_setup(request.parameters);
    const int width = target.spec().width, height = target.spec().height;
    const PreparedScene prepared =
        prepare_scene(request.scene, width, height, setup,
                      setup.painter ? &barycentrics::clip_polygon : nullptr, request.log);
    ShaderProgram& program =
        gl.program(shader_file(info_.folder(), "zbuffer.vert"), shader_file(info_.folder(), "zbuffer.frag"));
    program.use();
    const PipelineViewport& vp = prepared.viewport;
    glViewport(vp.x, vp.y, vp.width, vp.height);
    // A deliberately unset depth state, so that only 04.5 makes the depth test work.
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_TRUE);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    if (setup.painter) {
      request.log.stage("gl painter's algorithm: triangles in 04.3's order, depth test off");
      if (setup.reversed) glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);  // reversed clip space, all the same
      draw_indexed(prepared.mesh.vertices, painter_indices(prepared, setup.reversed));
    } else {
      request.log.stage(std::string("gl z-buffer: set_depth_state_gl (04.5) with ") +
                        depth_format_name(setup.state.format) + ", " + compare_name(setup.state.compare) +
                        "; program zbuffer.vert + zbuffer.frag, " +
                        std::to_string(prepared.drawable.size() / 3) + " triangles");
      set_depth_state_gl(setup.state);
      draw_indexed(prepared.mesh.vertices, prepared.drawable);
    }
    // Back to GL's defaults for whatever renders next in this context.
    glUseProgram(0);
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glViewport(0, 0, width, height);
  }

  TargetLayout gl_target(const RenderRequest& request) const override {
    TargetLayout layout;
    layout.depth_format = depth_format_from_name(request.parameters.text("depth_format"));
    return layout;
  }

 private:
  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_zbuffer_module(const ModuleName& name) {
  return std::make_unique<ZbufferModule>(name);
}

}  // namespace gfxlab

// Module 05 — Shading: the wiring between the framework and the student's functions and shaders.
#include <glad/gl.h>

#include <cmath>
#include <string>

#include "contracts/shading.h"
#include "gl/render_target.h"
#include "gl/vertex_buffer.h"
#include "module_api/gl_session.h"
#include "module_api/implementation.h"
#include "module_api/module.h"
#include "modules/05_shading/pipeline.h"

namespace gfxlab {

namespace {

using namespace shading;

void set_object_uniforms(const ShaderProgram& program, const PreparedObject& part) {
  glUniformMatrix4fv(program.uniform("u_model"), 1, GL_FALSE, &part.object->model[0][0]);
  glUniform3fv(program.uniform("u_ka"), 1, &part.ka[0]);
  glUniform3fv(program.uniform("u_ks"), 1, &part.ks[0]);
  glUniform1f(program.uniform("u_shininess"), part.shininess);
  glUniform1i(program.uniform("u_has_ambient"), part.has_ambient ? 1 : 0);
}

class ShadingModule final : public Module {
 public:
  explicit ShadingModule(const ModuleName& name) {
    info_.name_from(name);
    info_.tasks = {
        {"05.1", 10, "Lambertian diffuse: kd max(0, N.L) times the light"},
        {"05.2", 10, "Phong specular: max(0, R.V)^shininess"},
        {"05.3", 15, "Blinn-Phong specular (half vector) and shade_point: ambient + diffuse + specular"},
        {"05.4", 15, "light types: ambient, directional, point (1/d^2), spot (smooth cone)"},
        {"05.5", 25, "normal matrix, face normals; flat, Gouraud and Phong shading (cpu)"},
        {"05.6", 25, "GL version: the model, the light types and the three modes in GLSL"},
    };
    info_.parameters = {
        choice_parameter(
            "shading", names_of(kShadingModeNames), shading_mode_name(ShadingMode::Phong),
            "where the model is evaluated: per triangle (flat), per vertex (Gouraud), per pixel (Phong)"),
        choice_parameter("specular", names_of(kSpecularModelNames), specular_model_name(SpecularModel::Phong),
                         "the specular term: R.V (Phong) or N.H (Blinn-Phong)"),
        choice_parameter("tessellation", {"scene", "8", "16", "32", "64", "128"}, "scene",
                         "slices of every uv_sphere (stacks = slices / 2); scene: as the scene says"),
    };
    info_.quality_knob = "shading";
    info_.sweep_series = "tessellation";
    info_.buffers = {depth_buffer_view(),
                     {"normals",
                      "the unit world normal each pixel is lit with (05.5's normal matrix, "
                      "interpolated) as the colour n / 2 + 1/2: x red, y green, z blue"}};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "sphere_point.json",        dir + "lights_all_types.json",
                    dir + "non_uniform_scale.json",   dir + "torus_specular.json",
                    dir + "stability_shininess.json", dir + "stability_lights.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const ShadingSetup setup = shading_setup(request.parameters);
    const PreparedScene prepared =
        prepare_scene(request.scene, request.width, request.height, setup.tessellation);
    request.log.stage("cpu vertex stage: " + std::to_string(prepared.mesh.triangle_count()) +
                      " triangles; normal matrix (05.5) per object");
    render_shaded_cpu(prepared, setup, framebuffer, request.log);
    if (request.buffer && request.buffer->wants("normals"))
      request.buffer->keep(normals_picture_cpu(prepared, request.width, request.height));
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const ShadingSetup setup = shading_setup(request.parameters);
    const int width = target.spec().width, height = target.spec().height;
    const PreparedScene prepared = prepare_scene(request.scene, width, height, setup.tessellation);
    const std::map<std::string, std::string> defines = {
        {"MAX_LIGHTS", std::to_string(kMaxLights)},
        {"SHADING_MODE", std::to_string(static_cast<int>(setup.mode))},
        {"BLINN_PHONG", setup.specular == SpecularModel::BlinnPhong ? "1" : "0"}};
    // The student's lighting model, written once, goes into both stages.
    ShaderProgram& program = gl.program(student_file(info_.folder(), "shading.vert").string(),
                                        student_file(info_.folder(), "shading.frag").string(), defines,
                                        {lighting_model_file(info_.folder())});
    program.use();
    const PipelineViewport& vp = prepared.viewport;
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glUniform3fv(program.uniform("u_eye"), 1, &prepared.eye[0]);
    set_light_uniforms(program, prepared.lights);
    const std::vector<VertexAttribute> attributes = {{0, 4, 0}, {1, 3, 4}, {2, 3, 7}, {3, 3, 10}, {4, 3, 13}};
    for (const PreparedObject& part : prepared.parts) {
      if (part.triangle_count == 0) continue;
      const std::vector<float> data = gl_vertex_data(prepared, part);
      std::vector<std::uint32_t> indices(part.triangle_count * 3);
      for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<std::uint32_t>(i);
      set_object_uniforms(program, part);
      VertexBuffer buffer(data, 16, attributes, indices);
      buffer.draw_triangles();
    }
    request.log.stage(std::string("gl ") + shading_mode_name(setup.mode) + " shading, " +
                      specular_model_name(setup.specular) +
                      " specular: program shading.vert + shading.frag (" + student_directory().string() +
                      "), " + std::to_string(prepared.mesh.triangle_count()) + " triangles un-indexed, " +
                      std::to_string(prepared.lights.size()) + " lights, back faces culled");
    if (request.buffer && request.buffer->wants("normals"))
      request.buffer->keep(normals_picture_gl(gl, prepared, width, height));
    glDisable(GL_CULL_FACE);
    glUseProgram(0);
    glViewport(0, 0, width, height);
    target.bind();
  }

  /// The normals buffer view, GL version: the framework's normals shaders over the same vertex data,
  /// into a target of its own (the image stays the shaded one), read back. Leaves culling on.
  Image normals_picture_gl(GlSession& gl, const PreparedScene& prepared, int width, int height) const {
    RenderTarget normals(RenderTargetSpec{width, height, true});
    normals.bind();
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const PipelineViewport& vp = prepared.viewport;
    glViewport(vp.x, vp.y, vp.width, vp.height);
    ShaderProgram& program =
        gl.program(shader_file(info_.folder(), "normals.vert"), shader_file(info_.folder(), "normals.frag"));
    program.use();
    const std::vector<VertexAttribute> attributes = {{0, 4, 0}, {1, 3, 4}, {2, 3, 7}, {3, 3, 10}, {4, 3, 13}};
    for (const PreparedObject& part : prepared.parts) {
      if (part.triangle_count == 0) continue;
      glUniformMatrix4fv(program.uniform("u_model"), 1, GL_FALSE, &part.object->model[0][0]);
      std::vector<std::uint32_t> indices(part.triangle_count * 3);
      for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<std::uint32_t>(i);
      VertexBuffer buffer(gl_vertex_data(prepared, part), 16, attributes, indices);
      buffer.draw_triangles();
    }
    return normals.read_color();
  }

  /// CPU against GL: the mean and largest 8-bit difference over covered pixels.
  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    const CoveredDifference d = covered_difference(request.scene.background, cpu, gl, nullptr);
    return {{"cpu_gl_mean_abs_covered", d.mean, "8-bit steps"},
            {"cpu_gl_max_abs", static_cast<double>(d.max), "8-bit steps"},
            {"covered_pixels", static_cast<double>(d.pixels), "pixels"}};
  }

 private:
  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_shading_module(const ModuleName& name) {
  return std::make_unique<ShadingModule>(name);
}

}  // namespace gfxlab

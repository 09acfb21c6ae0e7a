// Module 07 — Shadow maps: the wiring between the framework and the student's functions and shaders.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <glm/trigonometric.hpp>

#include "contracts/shadow_maps.h"
#include "gl/render_target.h"
#include "gl/vertex_buffer.h"
#include "module_api/gl_session.h"
#include "module_api/implementation.h"
#include "module_api/module.h"
#include "modules/07_shadow_maps/gl.h"
#include "modules/07_shadow_maps/pipeline.h"

namespace gfxlab {

namespace {

using namespace shadow_maps;

/// The light uniforms of shading.h, plus u_light_shadow (shadow_maps.h): the shadow map of each light,
/// -1 for none.
void set_light_uniforms(const ShaderProgram& program, const std::vector<Light>& lights,
                        const std::vector<std::size_t>& shadow_lights) {
  shading::set_light_uniforms(program, lights);
  if (lights.empty()) return;
  std::vector<GLint> shadow(lights.size(), -1);
  for (std::size_t j = 0; j < shadow_lights.size(); ++j) shadow[shadow_lights[j]] = static_cast<GLint>(j);
  glUniform1iv(program.uniform("u_light_shadow"), static_cast<GLsizei>(shadow.size()), shadow.data());
}

/// "name[j]" (built by appending: GCC 12 warns falsely about operator+ here).
std::string indexed(const char* name, std::size_t j) {
  std::string out(name);
  out.append("[").append(std::to_string(j)).append("]");
  return out;
}

/// The shadow-map uniforms of shadow_maps.h; the map textures on units 0 .. casters - 1.
void set_shadow_uniforms(const ShaderProgram& program, const std::vector<ShadowCaster>& casters,
                         const std::vector<std::unique_ptr<GlShadowMap>>& maps, const ShadowSetup& setup) {
  glUniform1i(program.uniform("u_shadow_size"), setup.map_size);
  glUniform1f(program.uniform("u_bias_amount"), setup.settings.bias_amount);
  glUniform1f(program.uniform("u_normal_offset_texels"), setup.settings.normal_offset_texels);
  for (std::size_t j = 0; j < casters.size(); ++j) {
    const Light& light = casters[j].light;
    // The world size of a texel (directional: the student's 07.3) or of a texel per unit of distance
    // along the spot's axis (the shader multiplies by the distance).
    const double texel =
        light.type == LightType::Directional
            ? texel_world_size(light, casters[j].bounds, glm::vec3(0), setup.map_size)  // 07.3
            : 2.0 *
                  std::tan(glm::radians(std::clamp(double{light.outer_degrees}, double{kMinSpotHalfDegrees},
                                                   double{kMaxSpotHalfDegrees}))) /
                  setup.map_size;
    glUniformMatrix4fv(program.uniform(indexed("u_shadow_matrix", j).c_str()), 1, GL_FALSE,
                       &casters[j].view_projection[0][0]);
    glUniform1f(program.uniform(indexed("u_shadow_texel_world", j).c_str()), static_cast<float>(texel));
    glUniform1f(program.uniform(indexed("u_shadow_near", j).c_str()), light.shadow_near);
    glUniform1i(program.uniform(indexed("u_shadow_map", j).c_str()), static_cast<GLint>(j));
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(j));
    glBindTexture(GL_TEXTURE_2D, maps[j]->texture());
  }
  glActiveTexture(GL_TEXTURE0);
}

void set_object_uniforms(const ShaderProgram& program, const shading::PreparedObject& part) {
  glUniform3fv(program.uniform("u_ka"), 1, &part.ka[0]);
  glUniform3fv(program.uniform("u_ks"), 1, &part.ks[0]);
  glUniform1f(program.uniform("u_shininess"), part.shininess);
  glUniform1i(program.uniform("u_has_ambient"), part.has_ambient ? 1 : 0);
}

class ShadowMapsModule final : public Module {
 public:
  /// Module 07 named `name`, lighting with the student's module 05 named `shading`.
  ShadowMapsModule(const ModuleName& name, const ModuleName& shading) : shading_folder_(shading.folder()) {
    info_.name_from(name);
    info_.tasks = {
        {"07.1", 15, "the light's view-projection (orthographic / perspective) and the depth pass"},
        {"07.2", 15, "world to light space, the texel of a point and the shadow test"},
        {"07.3", 15, "constant bias, slope-scaled bias and normal offset"},
        {"07.4", 15, "percentage-closer filtering over (2r+1) x (2r+1) texels"},
        {"07.5", 10, "outside the light's frustum is lit (clamp-to-border), NaN-safe visibility"},
        {"07.6", 30, "GL version: light space, bias, PCF and the border rule in GLSL"},
    };
    info_.parameters = {
        number_parameter("map_size", Parameter::Type::Int, 256, 4096, "1024",
                         "shadow map width and height in texels"),
        number_parameter("pcf_radius", Parameter::Type::Int, 0, 3, "1",
                         "percentage-closer filtering radius r: (2r+1)^2 taps; 0 is the plain test"),
        choice_parameter("bias", names_of(kBiasModeNames), bias_mode_name(BiasMode::SlopeScaled),
                         "the cure for shadow acne (07.3)"),
        number_parameter("bias_amount", Parameter::Type::Float, 0, 0.02, "0.002",
                         "depth bias in depth units (constant, slope_scaled)"),
        number_parameter("normal_offset_texels", Parameter::Type::Float, 0, 8, "1.5",
                         "normal offset in shadow-map texels (normal_offset)"),
        choice_parameter("view", names_of(kViewNames), name_of(kViewNames, View::Shaded),
                         "the shaded scene, or the first shadow-casting light's visibility as grey "
                         "(the sweep's ground truth needs visibility)"),
    };
    info_.quality_knob = "map_size";
    info_.sweep_series = "pcf_radius";
    info_.sweep_sets = {"view=visibility"};  // the truth is a visibility mask
    info_.buffers = {depth_buffer_view(),
                     {"shadow_map",
                      "the first shadow-casting light's shadow map, as the depth pass stored it: "
                      "nearest (yellow) to farthest (blue), black where nothing was drawn"}};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "box_sphere_sun.json", dir + "spot_columns.json",     dir + "grazing_light.json",
                    dir + "parallel_light.json", dir + "light_inside_box.json", dir + "extreme_near_far.json",
                    dir + "no_shadows.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const ShadowSetup setup = shadow_setup(request.parameters);
    const shading::PreparedScene prepared =
        shading::prepare_scene(request.scene, request.width, request.height, 0);
    const std::vector<std::size_t> shadow_lights = shadow_light_indices(prepared.scene, prepared.lights);
    const std::vector<ShadowCaster> casters = shadow_casters(prepared, setup.map_size, true, request.log);
    if (request.buffer && request.buffer->wants("shadow_map") && !casters.empty())
      request.buffer->keep(shadow_map_picture(casters.front().map.size, casters.front().map.depth));
    render_shadowed_cpu(prepared, casters, shadow_lights, setup, framebuffer, request.log);
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const ShadowSetup setup = shadow_setup(request.parameters);
    const int width = target.spec().width, height = target.spec().height;
    const shading::PreparedScene prepared = shading::prepare_scene(request.scene, width, height, 0);
    const std::vector<std::size_t> shadow_lights = shadow_light_indices(prepared.scene, prepared.lights);
    const std::vector<ShadowCaster> casters = shadow_casters(prepared, setup.map_size, false, request.log);
    std::vector<std::unique_ptr<GlShadowMap>> maps;
    for (const ShadowCaster& caster : casters) {
      maps.push_back(std::make_unique<GlShadowMap>(setup.map_size));
      maps.back()->render(gl, info_.folder(), prepared, caster.view_projection);
      request.log.buffer("gl shadow map texture DEPTH_COMPONENT24 " + std::to_string(setup.map_size) + "x" +
                         std::to_string(setup.map_size) +
                         ", clamp to border (depth 1), nearest, for light '" + caster.light.name + "'");
      request.log.stage("gl shadow pass: depth-only FBO, light '" + caster.light.name + "', " +
                        std::to_string(prepared.mesh.triangle_count()) + " triangles, both faces");
    }
    if (request.buffer && request.buffer->wants("shadow_map") && !maps.empty())
      request.buffer->keep(shadow_map_picture(maps.front()->size(), maps.front()->read_depth()));
    target.bind();
    const std::map<std::string, std::string> defines = {
        {"MAX_LIGHTS", std::to_string(shading::kMaxLights)},
        {"SHADOW_MAPS", std::to_string(casters.size())},
        {"PCF_RADIUS", std::to_string(std::clamp(setup.settings.pcf_radius, 0, kMaxPcfRadius))},
        {"BIAS_MODE", std::to_string(static_cast<int>(setup.settings.bias))},
        {"VIEW", setup.view == View::Visibility ? "1" : "0"},
        {"BLINN_PHONG", "1"}};
    ShaderProgram& program = gl.program(student_file(info_.folder(), "shadow_maps.vert").string(),
                                        student_file(info_.folder(), "shadow_maps.frag").string(), defines,
                                        {shading::lighting_model_file(shading_folder_)});
    program.use();
    const PipelineViewport& vp = prepared.viewport;
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glUniform3fv(program.uniform("u_eye"), 1, &prepared.eye[0]);
    set_light_uniforms(program, prepared.lights, shadow_lights);
    set_shadow_uniforms(program, casters, maps, setup);
    const std::vector<VertexAttribute> attributes = {{0, 4, 0}, {1, 3, 4}, {2, 3, 7}, {3, 3, 10}};
    for (const shading::PreparedObject& part : prepared.parts) {
      if (part.triangle_count == 0) continue;
      set_object_uniforms(program, part);
      VertexBuffer buffer(shadow_maps::gl_vertex_data(prepared, part), 13, attributes,
                          shadow_maps::gl_indices(prepared, part));
      buffer.draw_triangles();
    }
    request.log.stage(std::string("gl shaded pass: program shadow_maps.vert + shadow_maps.frag (") +
                      student_directory().string() + "), " + std::to_string(casters.size()) +
                      " shadow map(s), bias " + bias_mode_name(setup.settings.bias) + ", pcf radius " +
                      std::to_string(setup.settings.pcf_radius) + ", back faces culled");
    for (std::size_t j = 0; j < maps.size(); ++j) {
      glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(j));
      glBindTexture(GL_TEXTURE_2D, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_CULL_FACE);
    glUseProgram(0);
    glViewport(0, 0, width, height);
  }

  /// CPU against GL: pixels differing by more than 2 steps, the largest difference, the mean.
  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    (void)request;
    std::size_t over = 0;
    int worst = 0;
    double sum = 0;
    for (int y = 0; y < cpu.height(); ++y)
      for (int x = 0; x < cpu.width(); ++x) {
        int d = 0;
        for (int k = 0; k < 3; ++k) {
          const int diff =
              std::abs(int{quantize_channel(cpu.at(x, y)[k])} - int{quantize_channel(gl.at(x, y)[k])});
          d = std::max(d, diff);
          sum += diff;
        }
        worst = std::max(worst, d);
        if (d > 2) ++over;
      }
    const double n = 3.0 * cpu.width() * cpu.height();
    return {{"cpu_gl_pixels_over_2", static_cast<double>(over), "pixels"},
            {"cpu_gl_max_abs", static_cast<double>(worst), "8-bit steps"},
            {"cpu_gl_mean_abs", n > 0 ? sum / n : 0.0, "8-bit steps"}};
  }

 private:
  ModuleInfo info_;
  std::string shading_folder_;  ///< module 05's folder: its lighting.glsl is the prelude of the shaders
};

}  // namespace

std::unique_ptr<Module> make_shadow_maps_module(const ModuleName& name, const ModuleName& shading) {
  return std::make_unique<ShadowMapsModule>(name, shading);
}

}  // namespace gfxlab

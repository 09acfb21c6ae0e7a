// Module 06 — Texturing: the wiring between the framework and the student's functions.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>

#include "contracts/texturing.h"
#include "gl/render_target.h"
#include "gl/vertex_buffer.h"
#include "module_api/gl_session.h"
#include "module_api/implementation.h"
#include "module_api/module.h"
#include "modules/03_barycentrics/pipeline.h"
#include "modules/06_texturing/gl.h"
#include "modules/06_texturing/pipeline.h"

namespace gfxlab {

namespace {

using namespace texturing;

/// Each texture's levels for this render: the base level, or the student's pyramid (06.4) for
/// trilinear, stored in 8 bits as GL_RGBA8 holds them.
std::map<std::string, std::vector<Image>> texture_levels(const PreparedScene& prepared, Filter filter) {
  std::map<std::string, std::vector<Image>> out;
  for (const SceneTexture& t : prepared.textures.entries) {
    if (t.cube) continue;
    std::vector<Image> levels =
        filter == Filter::Trilinear ? build_pyramid(t.image) : std::vector<Image>{t.image};
    for (Image& level : levels) level = quantized(level);
    out[t.name] = std::move(levels);
  }
  return out;
}

/// The uv the texture is sampled at for attributes `object_position` and `mesh_uv` on face `cell`:
/// 06.1's projection (or the mesh's uv), the atlas cell, then the material's uv_scale.
glm::vec2 texture_uv(const Material& material, const SceneTexture* texture, glm::vec3 object_position,
                     glm::vec2 mesh_uv, int cell) {
  glm::vec2 uv = mesh_uv;
  switch (material.uv_projection) {
    case UvProjection::Planar:
      uv = planar_uv(object_position);
      break;
    case UvProjection::Cylindrical:
      uv = cylindrical_uv(object_position);
      break;
    case UvProjection::Spherical:
      uv = spherical_uv(object_position);
      break;
    case UvProjection::Mesh:
      break;
  }
  if (texture && texture->atlas_columns > 0)
    uv = atlas_uv(uv, cell, texture->atlas_columns, texture->atlas_rows);
  return uv * material.uv_scale;
}

/// The CPU version's fragment shader for one object: kd * texel, mixed with the environment.
class CpuShader {
 public:
  /// With `show_level`, the fragment's colour is its mip level λ (06.5) through the buffer views' ramp
  /// (level 0 dark blue, the coarsest yellow) instead of its shaded colour: the mip_level buffer view.
  CpuShader(const PreparedObject& object, const std::vector<Image>* levels, const TexturingSetup& setup,
            glm::vec3 eye, bool show_level = false)
      : object_(object), levels_(levels), setup_(setup), eye_(eye), show_level_(show_level) {}

  Color operator()(const software::Fragment& f) const {
    if (show_level_) return level_colour(f);
    const Material& material = object_.object->material;
    Color color = f.varyings[kVertexColor];
    if (levels_ && !levels_->empty()) color *= texel(f);
    if (object_.environment && material.reflectivity > 0) {
      const glm::vec3 world =
          glm::vec3(object_.object->model * glm::vec4(glm::vec3(f.varyings[kObjectPosition]), 1));
      const glm::vec3 incident = world - eye_;
      const float length = glm::length(incident);
      const glm::vec3 r = reflect_direction(length > 0 ? incident / length : incident,
                                            glm::vec3(f.varyings[kWorldNormal]));  // 06.6
      const Color environment = sample_cube(object_.environment->faces, r);        // 06.6
      color = (1 - material.reflectivity) * color + material.reflectivity * environment;
    }
    color.a = 1;
    return color;
  }

 private:
  /// The uv at pixel (x, y) of the fragment's triangle, interpolated by 06.2 from 03.1's weights.
  glm::vec2 uv_at(const software::RasterTriangle& r, int x, int y) const {
    const glm::dvec3 lambda =
        barycentrics::barycentric_from_edges(r.edges_at(x, y), r.setup.twice_area);  // 03.1
    const auto corners = [&](int slot) {
      return std::array<glm::vec4, 3>{r.corners[0][slot], r.corners[1][slot], r.corners[2][slot]};
    };
    const glm::vec4 object =
        interpolate_attribute(lambda, r.inv_w, corners(kObjectPosition), setup_.interpolation);
    const glm::vec4 mesh = interpolate_attribute(lambda, r.inv_w, corners(kMeshUv), setup_.interpolation);
    return texture_uv(object_.object->material, object_.texture, glm::vec3(object), glm::vec2(mesh),
                      static_cast<int>(r.source / 2));
  }

  Color texel(const software::Fragment& f) const {
    const software::RasterTriangle& r = *f.raster;
    const glm::vec2 uv = uv_at(r, f.x, f.y);
    const Image& base = levels_->front();
    if (setup_.filter == Filter::Nearest) return sample_nearest(base, uv, setup_.wrap);    // 06.3
    if (setup_.filter == Filter::Bilinear) return sample_bilinear(base, uv, setup_.wrap);  // 06.3
    // Derivatives as llvmpipe takes them: differences within the pixel's 2x2 quad, one level per quad.
    return sample_trilinear(*levels_, uv, level(r, f.x, f.y), setup_.wrap);  // 06.5
  }

  /// The mip level λ of pixel (x, y), from the uv differences within its 2x2 quad (06.5).
  float level(const software::RasterTriangle& r, int x, int y) const {
    const Image& base = levels_->front();
    const int x0 = x & ~1, y0 = y & ~1;
    const glm::vec2 a = uv_at(r, x0, y0), dx = uv_at(r, x0 + 1, y0) - a, dy = uv_at(r, x0, y0 + 1) - a;
    return level_of_detail(dx.x, dx.y, dy.x, dy.y, base.width(), base.height(),
                           static_cast<int>(levels_->size()));  // 06.5
  }

  /// The mip_level view: λ over the pyramid's levels through the ramp; untextured surfaces dark grey.
  Color level_colour(const software::Fragment& f) const {
    if (!levels_ || levels_->empty()) return Color(0.15f, 0.15f, 0.15f, 1);
    const float top = std::max(1.0f, static_cast<float>(levels_->size() - 1));
    return ramp_colour(level(*f.raster, f.x, f.y) / top);
  }

  const PreparedObject& object_;
  const std::vector<Image>* levels_;
  TexturingSetup setup_;
  glm::vec3 eye_;
  bool show_level_ = false;
};

std::string setup_text(const TexturingSetup& setup) {
  return std::string(filter_name(setup.filter)) + ", " + wrap_name(setup.wrap) + ", " +
         (setup.interpolation == barycentrics::Interpolation::Perspective ? "perspective" : "screen-space") +
         " uv, " + std::to_string(setup.supersampling) + " sample(s) per pixel";
}

void set_uniforms(ShaderProgram& program, const PreparedObject& object, const TexturingSetup& setup,
                  glm::vec3 eye) {
  const Material& m = object.object->material;
  glUniform1i(program.uniform("u_projection"), static_cast<int>(m.uv_projection));
  glUniform2f(program.uniform("u_uv_scale"), m.uv_scale.x, m.uv_scale.y);
  const bool atlas = object.texture && object.texture->atlas_columns > 0;
  glUniform2i(program.uniform("u_atlas"), atlas ? object.texture->atlas_columns : 0,
              atlas ? object.texture->atlas_rows : 0);
  glUniform1i(program.uniform("u_has_texture"), object.texture ? 1 : 0);
  glUniform1i(program.uniform("u_texture"), 0);
  glUniform1i(program.uniform("u_screen_space"),
              setup.interpolation == barycentrics::Interpolation::ScreenSpace);
  const bool environment = object.environment && m.reflectivity > 0;
  glUniform1i(program.uniform("u_has_environment"), environment ? 1 : 0);
  glUniform1i(program.uniform("u_environment"), 1);
  glUniform1f(program.uniform("u_reflectivity"), environment ? m.reflectivity : 0.0f);
  glUniform3f(program.uniform("u_eye"), eye.x, eye.y, eye.z);
}

class TexturingModule final : public Module {
 public:
  explicit TexturingModule(const ModuleName& name) {
    info_.name_from(name);
    info_.tasks = {
        {"06.1", 20,
         "uv from position: planar, cylindrical, spherical projections, the atlas; the GLSL lookup"},
        {"06.2", 10, "perspective-correct uv, and the screen-space version beside it"},
        {"06.3", 20, "wrap modes; nearest and bilinear sampling"},
        {"06.4", 15, "the mipmap pyramid by box filtering, sizes that are not powers of two"},
        {"06.5", 20, "level of detail from screen-space derivatives; trilinear filtering"},
        {"06.6", 15, "environment mapping: reflection vector, cube map face, lookup (CPU and GL)"},
    };
    info_.parameters = {
        choice_parameter(
            "filter", names_of(kFilterNames), filter_name(Filter::Trilinear),
            "GL_NEAREST, GL_LINEAR (base level) or GL_LINEAR_MIPMAP_LINEAR (your pyramid and level of "
            "detail)"),
        choice_parameter("wrap", names_of(kWrapNames), wrap_name(WrapMode::Repeat),
                         "the wrap mode along s and t"),
        choice_parameter("interpolation", names_of(barycentrics::kInterpolationNames),
                         name_of(barycentrics::kInterpolationNames, barycentrics::Interpolation::Perspective),
                         "uv and object position perspective-correct or linear in the window (06.2)"),
        choice_parameter("supersampling", {"1", "4", "16"}, "1",
                         "samples per pixel: render at 1, 2 or 4 times the size and box-filter down"),
    };
    info_.quality_knob = "filter";
    info_.sweep_series = "supersampling";
    info_.buffers = {depth_buffer_view(),
                     {"mip_level",
                      "the level of detail λ each pixel's texture lookup takes (06.5, from its 2x2 quad's uv "
                      "differences), level 0 dark blue to the coarsest yellow; untextured surfaces grey. CPU "
                      "only: the GL version's λ is computed inside your shader",
                      true, false}};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "grazing_checker_plane.json", dir + "projections.json",
                    dir + "perspective_quad.json",      dir + "wrap_modes.json",
                    dir + "environment.json",           dir + "stability_tiny_textures.json",
                    dir + "stability_huge_uv.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const TexturingSetup setup = texturing_setup(request.parameters);
    const int scale = setup.scale();
    const int width = request.width * scale, height = request.height * scale;
    const PreparedScene prepared = prepare_texturing(request.scene, width, height, request.log);
    const bool show_level = request.buffer && request.buffer->wants("mip_level");
    // The mip_level view shows λ over the whole pyramid, whatever the filter samples.
    const auto levels = texture_levels(prepared, show_level ? Filter::Trilinear : setup.filter);
    Framebuffer target(width, height, true, request.scene.background);
    software::DrawSettings settings;  // unorm24, less, perspective-correct varyings (06.2 does the uv)
    software::DrawStats stats;
    for (const PreparedObject& object : prepared.objects) {
      const std::vector<Image>* object_levels = object.texture ? &levels.at(object.texture->name) : nullptr;
      const CpuShader shader(object, object_levels, setup, prepared.eye, show_level);
      software::draw(object.vertices, object.indices, prepared.viewport, settings, std::cref(shader), target,
                     &stats);
    }
    request.log.stage("cpu texturing: " + setup_text(setup) + "; " + stats.describe());
    if (show_level) {  // the picture is the pass drawn with λ as colour; the image is that picture too
      request.buffer->keep(box_downsample(target.color, scale));
      request.log.stage("cpu mip_level view: each pixel's level of detail (06.5) through the ramp");
    }
    framebuffer.color = box_downsample(target.color, scale);
    if (scale == 1) framebuffer.depth = std::move(target.depth);  // the depth buffer view (GL: the same)
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const TexturingSetup setup = texturing_setup(request.parameters);
    const int width = target.spec().width, height = target.spec().height;
    const PreparedScene prepared = prepare_texturing(request.scene, width, height, request.log);
    const auto levels = texture_levels(prepared, setup.filter);
    ShaderProgram& program = gl.program(student_file(info_.folder(), "texturing.vert").string(),
                                        student_file(info_.folder(), "texturing.frag").string());
    program.use();
    std::map<std::string, std::unique_ptr<GlTexture>> textures;
    for (const SceneTexture& t : prepared.textures.entries) {
      auto texture = std::make_unique<GlTexture>();
      if (t.cube)
        upload_cube_map(*texture, t.faces);
      else
        upload_texture_2d(*texture, levels.at(t.name), setup.filter, setup.wrap);
      textures[t.name] = std::move(texture);
    }
    const PipelineViewport& vp = prepared.viewport;
    glViewport(vp.x, vp.y, vp.width, vp.height);
    const std::vector<VertexAttribute> attributes = {{0, 4, 0}, {1, 3, 4},  {2, 2, 7},
                                                     {3, 3, 9}, {4, 3, 12}, {5, 4, 15}};
    std::size_t triangles = 0;
    for (const PreparedObject& object : prepared.objects) {
      if (object.indices.empty()) continue;
      set_uniforms(program, object, setup, prepared.eye);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, object.texture ? textures.at(object.texture->name)->id() : 0);
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_CUBE_MAP,
                    object.environment ? textures.at(object.environment->name)->id() : 0);
      glActiveTexture(GL_TEXTURE0);
      const VertexBuffer buffer(object.gl_vertices, kGlFloatsPerVertex, attributes, object.indices);
      buffer.draw_triangles();
      triangles += object.indices.size() / 3;
    }
    request.log.stage(
        "gl texturing: " + setup_text(setup) + "; program texturing.vert + texturing.frag, " +
        std::to_string(triangles) + " triangles, " + std::to_string(textures.size()) + " textures" +
        (setup.filter == Filter::Trilinear ? " (your 06.4 pyramid uploaded level by level)" : ""));
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    glViewport(0, 0, width, height);
  }

  TargetLayout gl_target(const RenderRequest& request) const override {
    TargetLayout layout;
    layout.scale = texturing_setup(request.parameters).scale();
    return layout;
  }

  /// CPU against GL: the largest channel difference and the share of pixels more than one step apart.
  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    (void)request;
    const ChannelAgreement a = channel_agreement(cpu, gl);
    return {{"cpu_gl_max_channel", static_cast<double>(a.max_steps), "8-bit steps"},
            {"cpu_gl_over_1_step", 100.0 * a.over_one, "% of pixels"},
            {"cpu_gl_over_4_steps", 100.0 * a.over_four, "% of pixels"}};
  }

 private:
  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_texturing_module(const ModuleName& name) {
  return std::make_unique<TexturingModule>(name);
}

}  // namespace gfxlab

// Module 07's framework side of the pipeline (see shadow_maps_pipeline.h).
#include "modules/07_shadow_maps/pipeline.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>

#include "core/errors.h"
#include "modules/software_pipeline/pipeline.h"

namespace gfxlab::shadow_maps {

ShadowSetup shadow_setup(const ParameterValues& parameters) {
  ShadowSetup setup;
  setup.map_size = parameters.integer("map_size");
  setup.settings.pcf_radius = parameters.integer("pcf_radius");
  if (const std::optional<BiasMode> bias = parse_name(kBiasModeNames, parameters.text("bias")))
    setup.settings.bias = *bias;
  setup.settings.bias_amount = static_cast<float>(parameters.number("bias_amount"));
  setup.settings.normal_offset_texels = static_cast<float>(parameters.number("normal_offset_texels"));
  setup.view = parse_name(kViewNames, parameters.text("view")).value_or(View::Shaded);
  return setup;
}

std::vector<std::size_t> shadow_light_indices(const Scene& scene, const std::vector<Light>& lights) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < lights.size(); ++i)
    if (lights[i].casts_shadows) out.push_back(i);
  if (static_cast<int>(out.size()) > kMaxShadowMaps)
    throw InputError(scene.file + ": lights: " + std::to_string(out.size()) +
                     " lights cast shadows, module 07 takes at most " + std::to_string(kMaxShadowMaps));
  return out;
}

std::vector<ShadowCaster> shadow_casters(const shading::PreparedScene& prepared, int map_size, bool cpu_map,
                                         StageLog& log) {
  std::vector<ShadowCaster> casters;
  const std::vector<std::size_t> indices = shadow_light_indices(prepared.scene, prepared.lights);
  if (indices.empty()) {
    log.skip("shadow pass: none (no light casts shadows): no light frustum, no shadow map");
    return casters;
  }
  const ShadowBounds bounds = shadow_bounds(prepared.world_position);
  for (std::size_t i : indices) {
    ShadowCaster caster;
    caster.light = prepared.lights[i];
    caster.bounds = bounds;
    caster.view_projection = light_view_projection(caster.light, bounds);  // 07.1
    const std::string frustum = caster.light.type == LightType::Directional ? "orthographic" : "perspective";
    if (cpu_map) {
      caster.map = render_shadow_map(prepared.world_position, prepared.mesh.indices, caster.view_projection,
                                     map_size);  // 07.1
      log.buffer("cpu shadow map " + std::to_string(map_size) + "x" + std::to_string(map_size) +
                 " (depth Unorm24) for light '" + caster.light.name + "'");
      log.stage("cpu shadow pass (07.1): light '" + caster.light.name + "', " + frustum + " frustum, " +
                std::to_string(prepared.mesh.triangle_count()) + " triangles, both faces, depth only");
    }
    casters.push_back(std::move(caster));
  }
  return casters;
}

namespace {

Color opaque(glm::vec3 c) {
  return Color(c, 1.0f);
}

}  // namespace

void render_shadowed_cpu(const shading::PreparedScene& prepared, const std::vector<ShadowCaster>& casters,
                         const std::vector<std::size_t>& shadow_lights, const ShadowSetup& setup,
                         Framebuffer& framebuffer, StageLog& log) {
  if (!framebuffer.depth) framebuffer.depth.emplace(framebuffer.width(), framebuffer.height());
  framebuffer.depth->clear(1.0f);
  const std::size_t count = prepared.world_position.size();
  std::vector<software::Vertex> vertices(count);
  for (std::size_t v = 0; v < count; ++v) {
    vertices[v].clip = prepared.mesh.vertices[v].position;
    vertices[v].varyings[0] = glm::vec4(prepared.world_position[v], 1.0f);
    vertices[v].varyings[1] = glm::vec4(shading::safe_normalize(prepared.world_normal[v]), 0.0f);
    vertices[v].varyings[2] = prepared.mesh.vertices[v].color;
  }
  software::DrawSettings settings;
  settings.culling = software::Culling::Back;
  settings.varying_count = 3;
  const software::FragmentShader shader = [&](const software::Fragment& f) {
    const shading::PreparedObject& part = prepared.parts[prepared.triangle_object[f.triangle]];
    shading::SurfacePoint s;
    s.position = glm::vec3(f.varyings[0]);
    s.normal = glm::vec3(f.varyings[1]);
    s.kd = glm::vec3(f.varyings[2]);
    s.ka = part.has_ambient ? part.ka : s.kd;
    s.ks = part.ks;
    s.shininess = part.shininess;
    std::vector<Light> lights = prepared.lights;
    float first = 1.0f;
    for (std::size_t c = 0; c < casters.size(); ++c) {
      const float visibility = shadow_visibility(casters[c], s.position, s.normal, setup.settings);  // 07.5
      const float v = std::isfinite(visibility) ? std::clamp(visibility, 0.0f, 1.0f) : 1.0f;
      lights[shadow_lights[c]].intensity *= v;
      if (c == 0) first = v;
    }
    if (setup.view == View::Visibility) return opaque(glm::vec3(first));
    return opaque(shading::shade_point(s, prepared.eye, lights, shading::SpecularModel::BlinnPhong));
  };
  software::DrawStats stats;
  software::draw(vertices, prepared.mesh.indices, prepared.viewport, settings, shader, framebuffer, &stats);
  log.stage(std::string("cpu shaded pass: ") +
            (setup.view == View::Visibility ? "visibility" : "Blinn-Phong") + ", " +
            std::to_string(casters.size()) + " shadow map(s), bias " + bias_mode_name(setup.settings.bias) +
            ", pcf radius " + std::to_string(setup.settings.pcf_radius) +
            ", back faces culled: " + stats.describe());
}

std::vector<float> gl_vertex_data(const shading::PreparedScene& prepared,
                                  const shading::PreparedObject& part) {
  std::vector<float> data;
  const std::size_t n = part.object->mesh.positions.size();
  data.reserve(n * 13);
  for (std::uint32_t v = part.first_vertex; v < part.first_vertex + n; ++v) {
    const glm::vec4 clip = prepared.mesh.vertices[v].position;
    const glm::vec3 p = prepared.world_position[v];
    const glm::vec3 normal = shading::safe_normalize(prepared.world_normal[v]);
    const Color kd = prepared.mesh.vertices[v].color;
    const float vertex[13] = {clip.x,   clip.y,   clip.z,   clip.w, p.x,  p.y, p.z,
                              normal.x, normal.y, normal.z, kd.r,   kd.g, kd.b};
    data.insert(data.end(), vertex, vertex + 13);
  }
  return data;
}

std::vector<std::uint32_t> gl_indices(const shading::PreparedScene& prepared,
                                      const shading::PreparedObject& part) {
  std::vector<std::uint32_t> out;
  out.reserve(part.triangle_count * 3);
  for (std::size_t i = part.first_triangle * 3; i < (part.first_triangle + part.triangle_count) * 3; ++i)
    out.push_back(prepared.mesh.indices[i] - part.first_vertex);
  return out;
}

}  // namespace gfxlab::shadow_maps

// Module 05's framework side of the pipeline (see pipeline.h).
#include "modules/05_shading/pipeline.h"

#include <glad/gl.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "gl/shader.h"
#include "modules/software_pipeline/pipeline.h"

namespace gfxlab::shading {

ShadingSetup shading_setup(const ParameterValues& parameters) {
  ShadingSetup setup;
  setup.mode = parse_name(kShadingModeNames, parameters.text("shading")).value_or(ShadingMode::Phong);
  setup.specular =
      parse_name(kSpecularModelNames, parameters.text("specular")).value_or(SpecularModel::Phong);
  const std::string& t = parameters.text("tessellation");
  setup.tessellation = t == "scene" ? 0 : std::stoi(t);
  return setup;
}

Scene tessellated(const Scene& scene, int tessellation) {
  if (tessellation <= 0) return scene;
  Scene out = scene;
  for (auto& object : *out.objects)
    if (object.is_object() && object.value("shape", std::string()) == "uv_sphere") {
      object["slices"] = tessellation;
      object["stacks"] = std::max(2, tessellation / 2);
    }
  return out;
}

std::vector<Light> checked_lights(const Scene& scene) {
  std::vector<Light> lights = scene_lights(scene);
  if (static_cast<int>(lights.size()) > kMaxLights)
    throw InputError(scene.file + ": lights: " + std::to_string(lights.size()) +
                     " lights, module 05 takes at most " + std::to_string(kMaxLights));
  return lights;
}

namespace {

glm::vec3 to_vec3(const Color& c) {
  return {c.r, c.g, c.b};
}

}  // namespace

PreparedScene prepare_scene(const Scene& scene, int width, int height, int tessellation) {
  PreparedScene out;
  out.scene = tessellated(scene, tessellation);
  out.objects = cached_scene_objects(out.scene);
  out.viewport = pipeline_viewport(width, height);
  const Camera camera = scene_camera(out.scene);
  out.eye = camera.eye;
  out.lights = checked_lights(out.scene);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  out.mesh = vertex_stage(*out.objects, camera.view_projection(aspect), out.viewport);
  for (const SceneObject& object : *out.objects) {
    PreparedObject part;
    part.object = &object;
    part.normal_matrix = normal_matrix(object.model);  // 05.5
    part.first_vertex = static_cast<std::uint32_t>(out.world_position.size());
    part.first_triangle = out.triangle_object.size();
    part.triangle_count = object.mesh.triangle_count();
    part.has_ambient = object.material.has_ambient;
    part.ka = object.material.ambient;
    part.ks = object.material.specular;
    part.shininess = object.material.shininess;
    const bool normals = object.mesh.has_normals();
    for (std::size_t i = 0; i < object.mesh.positions.size(); ++i) {
      const glm::vec3 p = object.mesh.positions[i];
      const glm::vec3 n = normals ? object.mesh.normals[i] : glm::vec3(0.0f);
      out.object_position.push_back(p);
      out.object_normal.push_back(n);
      out.world_position.push_back(glm::vec3(object.model * glm::vec4(p, 1.0f)));
      out.world_normal.push_back(part.normal_matrix * n);
    }
    out.triangle_object.insert(out.triangle_object.end(), part.triangle_count,
                               static_cast<std::uint32_t>(out.parts.size()));
    out.parts.push_back(part);
  }
  return out;
}

SurfacePoint surface_at(const PreparedScene& prepared, const PreparedObject& part, std::uint32_t v,
                        glm::vec3 normal) {
  SurfacePoint s;
  s.position = prepared.world_position[v];
  s.normal = normal;
  s.kd = to_vec3(prepared.mesh.vertices[v].color);
  s.ka = part.has_ambient ? part.ka : s.kd;
  s.ks = part.ks;
  s.shininess = part.shininess;
  return s;
}

namespace {

/// Flat: one colour per triangle, shaded at its last corner with the face normal.
std::vector<glm::vec3> flat_colors(const PreparedScene& prepared, const ShadingSetup& setup) {
  std::vector<glm::vec3> colors(prepared.mesh.triangle_count());
  for (std::size_t t = 0; t < colors.size(); ++t) {
    const PreparedObject& part = prepared.parts[prepared.triangle_object[t]];
    const std::uint32_t* corner = &prepared.mesh.indices[3 * t];
    const glm::vec3 n = face_normal(prepared.object_position[corner[0]], prepared.object_position[corner[1]],
                                    prepared.object_position[corner[2]]);  // 05.5
    colors[t] = shade_point(surface_at(prepared, part, corner[2], part.normal_matrix * n), prepared.eye,
                            prepared.lights, setup.specular);
  }
  return colors;
}

Color opaque(glm::vec3 c) {
  return Color(c, 1.0f);
}

}  // namespace

void render_shaded_cpu(const PreparedScene& prepared, const ShadingSetup& setup, Framebuffer& framebuffer,
                       StageLog& log) {
  if (!framebuffer.depth) framebuffer.depth.emplace(framebuffer.width(), framebuffer.height());
  framebuffer.depth->clear(1.0f);
  const std::size_t count = prepared.world_position.size();
  std::vector<software::Vertex> vertices(count);
  for (std::size_t v = 0; v < count; ++v) vertices[v].clip = prepared.mesh.vertices[v].position;
  software::DrawSettings settings;
  settings.culling = software::Culling::Back;
  std::vector<glm::vec3> flat;
  software::FragmentShader shader;
  if (setup.mode == ShadingMode::Flat) {
    settings.varying_count = 0;
    flat = flat_colors(prepared, setup);
    shader = [&flat](const software::Fragment& f) { return opaque(flat[f.triangle]); };
  } else if (setup.mode == ShadingMode::Gouraud) {
    settings.varying_count = 1;
    for (const PreparedObject& part : prepared.parts)
      for (std::uint32_t v = part.first_vertex; v < part.first_vertex + part.object->mesh.positions.size();
           ++v)
        vertices[v].varyings[0] =
            glm::vec4(shade_point(surface_at(prepared, part, v, prepared.world_normal[v]), prepared.eye,
                                  prepared.lights, setup.specular),
                      1.0f);
    shader = [](const software::Fragment& f) { return opaque(glm::vec3(f.varyings[0])); };
  } else {
    settings.varying_count = 3;
    for (std::size_t v = 0; v < count; ++v) {
      vertices[v].varyings[0] = glm::vec4(prepared.world_position[v], 1.0f);
      vertices[v].varyings[1] = glm::vec4(safe_normalize(prepared.world_normal[v]), 0.0f);
      vertices[v].varyings[2] = prepared.mesh.vertices[v].color;
    }
    shader = [&prepared, &setup](const software::Fragment& f) {
      const PreparedObject& part = prepared.parts[prepared.triangle_object[f.triangle]];
      SurfacePoint s;
      s.position = glm::vec3(f.varyings[0]);
      s.normal = glm::vec3(f.varyings[1]);
      s.kd = glm::vec3(f.varyings[2]);
      s.ka = part.has_ambient ? part.ka : s.kd;
      s.ks = part.ks;
      s.shininess = part.shininess;
      return opaque(shade_point(s, prepared.eye, prepared.lights, setup.specular));
    };
  }
  software::DrawStats stats;
  software::draw(vertices, prepared.mesh.indices, prepared.viewport, settings, shader, framebuffer, &stats);
  log.stage(std::string("cpu ") + shading_mode_name(setup.mode) + " shading, " +
            specular_model_name(setup.specular) + " specular, " + std::to_string(prepared.lights.size()) +
            " lights, back faces culled: " + stats.describe());
}

Image normals_picture_cpu(const PreparedScene& prepared, int width, int height) {
  Framebuffer framebuffer(width, height, true, Color(0, 0, 0, 1));
  std::vector<software::Vertex> vertices(prepared.world_position.size());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    vertices[v].clip = prepared.mesh.vertices[v].position;
    vertices[v].varyings[0] = glm::vec4(safe_normalize(prepared.world_normal[v]), 0.0f);
  }
  software::DrawSettings settings;
  settings.culling = software::Culling::Back;
  settings.varying_count = 1;
  const software::FragmentShader shader = [](const software::Fragment& f) {
    return opaque(safe_normalize(glm::vec3(f.varyings[0])) * 0.5f + 0.5f);
  };
  software::draw(vertices, prepared.mesh.indices, prepared.viewport, settings, shader, framebuffer, nullptr);
  return std::move(framebuffer.color);
}

std::vector<float> gl_vertex_data(const PreparedScene& prepared, const PreparedObject& part) {
  std::vector<float> data;
  data.reserve(part.triangle_count * 3 * 16);
  for (std::size_t t = part.first_triangle; t < part.first_triangle + part.triangle_count; ++t) {
    const std::uint32_t* corner = &prepared.mesh.indices[3 * t];
    const glm::vec3 face =
        face_normal(prepared.object_position[corner[0]], prepared.object_position[corner[1]],
                    prepared.object_position[corner[2]]);  // 05.5
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = corner[k];
      const glm::vec4 clip = prepared.mesh.vertices[v].position;
      const glm::vec3 p = prepared.object_position[v], n = prepared.object_normal[v];
      const Color kd = prepared.mesh.vertices[v].color;
      const float vertex[16] = {clip.x, clip.y, clip.z, clip.w, p.x,    p.y,  p.z,  n.x,
                                n.y,    n.z,    face.x, face.y, face.z, kd.r, kd.g, kd.b};
      data.insert(data.end(), vertex, vertex + 16);
    }
  }
  return data;
}

void set_light_uniforms(const ShaderProgram& program, const std::vector<Light>& lights) {
  const auto count = static_cast<GLsizei>(lights.size());
  std::vector<GLint> types;
  std::vector<float> colors, intensities, positions, directions, inner, outer;
  for (const Light& light : lights) {
    types.push_back(static_cast<GLint>(light.type));
    for (int k = 0; k < 3; ++k) {
      colors.push_back(light.color[k]);
      positions.push_back(light.position[k]);
      directions.push_back(light.direction[k]);
    }
    intensities.push_back(light.intensity);
    inner.push_back(light.inner_degrees);
    outer.push_back(light.outer_degrees);
  }
  glUniform1i(program.uniform("u_light_count"), count);
  if (count == 0) return;
  glUniform1iv(program.uniform("u_light_type"), count, types.data());
  glUniform3fv(program.uniform("u_light_color"), count, colors.data());
  glUniform1fv(program.uniform("u_light_intensity"), count, intensities.data());
  glUniform3fv(program.uniform("u_light_position"), count, positions.data());
  glUniform3fv(program.uniform("u_light_direction"), count, directions.data());
  glUniform1fv(program.uniform("u_light_inner_degrees"), count, inner.data());
  glUniform1fv(program.uniform("u_light_outer_degrees"), count, outer.data());
}

CoveredDifference covered_difference(const Color& background, const Image& a, const Image& b,
                                     const std::vector<bool>* covered) {
  CoveredDifference d;
  double sum = 0;
  const auto is_background = [&background](const Color& c) {
    for (int k = 0; k < 3; ++k)
      if (quantize_channel(c[k]) != quantize_channel(background[k])) return false;
    return true;
  };
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const bool in_truth = covered && (*covered)[static_cast<std::size_t>(y) * a.width() + x];
      if (!in_truth && is_background(a.at(x, y)) && is_background(b.at(x, y))) continue;
      ++d.pixels;
      for (int k = 0; k < 3; ++k) {
        const int diff =
            std::abs(int{quantize_channel(a.at(x, y)[k])} - int{quantize_channel(b.at(x, y)[k])});
        sum += diff;
        d.max = std::max(d.max, diff);
      }
    }
  d.mean = d.pixels > 0 ? sum / (3.0 * static_cast<double>(d.pixels)) : 0.0;
  return d;
}

}  // namespace gfxlab::shading

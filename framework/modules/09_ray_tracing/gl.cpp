// Module 09's GL host code (see gl.h).
#include "modules/09_ray_tracing/gl.h"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "contracts/shading.h"
#include "gl/buffer_texture.h"
#include "gl/render_target.h"
#include "module_api/implementation.h"
#include "module_api/module.h"
#include "modules/05_shading/pipeline.h"
#include "modules/09_ray_tracing/pipeline.h"

namespace gfxlab::ray_tracing {

namespace {

constexpr int kStackSize = 64;

void put(std::vector<float>& out, glm::vec3 v, float w) {
  out.insert(out.end(), {v.x, v.y, v.z, w});
}

/// The buffers of the contract's GL layout: nodes, triangles in BVH order with their materials,
/// their normals, the materials.
struct GlBuffers {
  std::vector<float> nodes, triangles, normals, materials;
};

/// `bvh` under a new root whose second child is a decoy: a leaf holding a "veil" triangle across the
/// camera's view just past the near plane, whose box is a point at 1e30 no ray meets. A traversal
/// that follows the tree never tests the veil; one that loops over every triangle or every leaf draws
/// the veil instead of the scene, and fails the image checks (the GL version's guard against a
/// shader that brute-forces; contracts/ray_tracing.h says the buffers may hold such triangles).
Bvh with_veil(const Bvh& bvh) {
  if (bvh.nodes.empty()) return bvh;
  Bvh out;
  const Aabb decoy{glm::vec3(1e30f), glm::vec3(1e30f)};
  out.nodes.push_back({enclose(bvh.nodes[0].bounds, decoy), static_cast<int>(bvh.nodes.size()) + 1, 0, 0});
  for (BvhNode node : bvh.nodes) {
    if (node.count == 0) ++node.first;  // an interior node's second child moved down by one
    out.nodes.push_back(node);
  }
  out.nodes.push_back({decoy, static_cast<int>(bvh.order.size()), 1, 0});
  out.order = bvh.order;
  out.order.push_back(-1);  // the veil
  return out;
}

GlBuffers gl_buffers(const TracedScene& scene, const Bvh& bvh) {
  GlBuffers out;
  for (const BvhNode& node : bvh.nodes) {
    put(out.nodes, node.bounds.lo, static_cast<float>(node.first));
    put(out.nodes, node.bounds.hi, static_cast<float>(node.count));
  }
  const RayCamera camera = ray_camera(scene.camera);
  const glm::vec3 veil = camera.eye + 1.01f * camera.near_plane * camera.forward;
  for (int index : bvh.order) {  // BVH order: a leaf's triangles are first .. first + count - 1
    if (index < 0) {
      put(out.triangles, veil - 1e3f * (camera.right + camera.up), 0.0f);
      put(out.triangles, veil + 1e3f * (2.0f * camera.right - camera.up), 0.0f);
      put(out.triangles, veil + 1e3f * (2.0f * camera.up - camera.right), 0.0f);
      for (int k = 0; k < 3; ++k) put(out.normals, -camera.forward, 0.0f);
      continue;
    }
    const auto i = static_cast<std::size_t>(index);
    const Triangle& t = scene.triangles[i];
    put(out.triangles, t.a, static_cast<float>(scene.triangle_material[i]));
    put(out.triangles, t.b, 0.0f);
    put(out.triangles, t.c, 0.0f);
    for (const glm::vec3& n : scene.normals[i]) put(out.normals, n, 0.0f);
  }
  for (const RtMaterial& m : scene.materials) {
    put(out.materials, m.kd, m.reflectivity);
    put(out.materials, m.ks, m.shininess);
  }
  return out;
}

void set_camera_uniforms(const ShaderProgram& program, const RayCamera& c, int width, int height) {
  glUniform3fv(program.uniform("u_eye"), 1, &c.eye[0]);
  glUniform3fv(program.uniform("u_forward"), 1, &c.forward[0]);
  glUniform3fv(program.uniform("u_right"), 1, &c.right[0]);
  glUniform3fv(program.uniform("u_up"), 1, &c.up[0]);
  glUniform1i(program.uniform("u_orthographic"), c.orthographic ? 1 : 0);
  glUniform1f(program.uniform("u_tan_half_fov_y"), c.tan_half_fov_y);
  glUniform1f(program.uniform("u_half_height"), c.half_height);
  glUniform1f(program.uniform("u_near"), c.near_plane);
  glUniform2f(program.uniform("u_size"), static_cast<float>(width), static_cast<float>(height));
}

void set_primitive_uniforms(const ShaderProgram& program, const TracedScene& scene) {
  std::vector<float> spheres, points, normals;
  std::vector<GLint> sphere_materials, plane_materials;
  for (const RtSphere& s : scene.spheres) {
    put(spheres, s.center, s.radius);
    sphere_materials.push_back(s.material);
  }
  for (const RtPlane& p : scene.planes) {
    points.insert(points.end(), {p.point.x, p.point.y, p.point.z});
    normals.insert(normals.end(), {p.normal.x, p.normal.y, p.normal.z});
    plane_materials.push_back(p.material);
  }
  const auto spheres_n = static_cast<GLsizei>(scene.spheres.size());
  const auto planes_n = static_cast<GLsizei>(scene.planes.size());
  glUniform1i(program.uniform("u_sphere_count"), spheres_n);
  glUniform1i(program.uniform("u_plane_count"), planes_n);
  if (spheres_n > 0) {
    glUniform4fv(program.uniform("u_spheres"), spheres_n, spheres.data());
    glUniform1iv(program.uniform("u_sphere_material"), spheres_n, sphere_materials.data());
  }
  if (planes_n > 0) {
    glUniform3fv(program.uniform("u_plane_point"), planes_n, points.data());
    glUniform3fv(program.uniform("u_plane_normal"), planes_n, normals.data());
    glUniform1iv(program.uniform("u_plane_material"), planes_n, plane_materials.data());
  }
}

}  // namespace

GlTraceInput gl_trace_input(const std::shared_ptr<const TracedScene>& scene, const RayTracingSetup& setup,
                            StageLog& log) {
  GlTraceInput input;
  const std::size_t n = scene->triangles.size();
  if (setup.accel == Accel::None || n <= kBruteForceLimit) {
    input.leaf = single_leaf(n, scene->bounds);
    log.skip("gl acceleration structure: none, one leaf of all " + std::to_string(n) +
             " triangles (brute force)");
    return input;
  }
  RayTracingSetup bvh_setup = setup;
  if (setup.accel == Accel::KdTreeSah) {  // GLSL traverses BVHs only
    bvh_setup.accel = Accel::BvhSah;
    bvh_setup.bvh.split = BvhSplit::Sah;
  }
  input.accel = cached_accelerator(scene, bvh_setup);  // 09.3
  log.stage("gl acceleration structure: " + input.accel->describe +
            (setup.accel == Accel::KdTreeSah ? " (the GL version traverses BVHs, not k-d trees)" : ""));
  return input;
}

void draw_gl(const TracedScene& scene, const GlTraceInput& input, const RayTracingSetup& setup, int width,
             int height, bool nodes_view, GlSession& gl, const std::string& module_folder, StageLog& log) {
  const std::map<std::string, std::string> defines = {
      {"MAX_SPHERES", std::to_string(kMaxSpheres)},        {"MAX_PLANES", std::to_string(kMaxPlanes)},
      {"MAX_LIGHTS", std::to_string(shading::kMaxLights)}, {"STACK_SIZE", std::to_string(kStackSize)},
      {"CHECKED_READS", setup.checked_reads ? "1" : "0"},  {"NODES_VIEW", nodes_view ? "1" : "0"}};
  ShaderProgram& program = gl.program(shader_file(module_folder, "ray_tracing.vert"),
                                      student_file(module_folder, "ray_tracing.frag").string(), defines,
                                      {shader_file(module_folder, "ray_tracing_given.glsl")});
  program.use();
  const Bvh uploaded = with_veil(input.bvh());
  const GlBuffers buffers = gl_buffers(scene, uploaded);
  const BufferTexture nodes(buffers.nodes), triangles(buffers.triangles), normals(buffers.normals),
      materials(buffers.materials);
  nodes.bind(program, "u_nodes", 0);
  triangles.bind(program, "u_triangles", 1);
  normals.bind(program, "u_normals", 2);
  materials.bind(program, "u_materials", 3);
  glUniform1i(program.uniform("u_node_count"), static_cast<GLint>(uploaded.nodes.size()));
  glUniform1i(program.uniform("u_triangle_count"), static_cast<GLint>(uploaded.order.size()));
  glUniform1i(program.uniform("u_material_count"), static_cast<GLint>(scene.materials.size()));
  set_camera_uniforms(program, ray_camera(scene.camera), width, height);
  set_primitive_uniforms(program, scene);
  shading::set_light_uniforms(program, scene.lights);
  glUniform3fv(program.uniform("u_background"), 1, &scene.background[0]);
  glUniform1i(program.uniform("u_max_depth"), setup.trace.max_depth);
  glUniform1i(program.uniform("u_guard"), static_cast<GLint>(setup.trace.guard));
  glUniform1f(program.uniform("u_epsilon"), scene.epsilon);
  glUniform1i(program.uniform("u_watertight"), setup.watertight ? 1 : 0);
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDeleteVertexArrays(1, &vao);
  for (int unit = 3; unit >= 0; --unit) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_BUFFER, 0);
  }
  glUseProgram(0);
  log.stage(std::string("gl trace: program ray_tracing.frag (") + student_directory().string() +
            "), one triangle over the viewport, buffer textures of " +
            std::to_string(input.bvh().nodes.size()) + " nodes and " +
            std::to_string(input.bvh().order.size()) + " triangles" +
            (nodes_view ? ", counting boxes tested" : ""));
}

Image gl_nodes_picture(const TracedScene& scene, const GlTraceInput& input, const RayTracingSetup& setup,
                       int width, int height, GlSession& gl, const std::string& module_folder) {
  RenderTarget target(RenderTargetSpec{width, height});
  target.bind();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  StageLog quiet;
  draw_gl(scene, input, setup, width, height, true, gl, module_folder, quiet);
  const Image counts = target.read_color();
  std::vector<std::uint32_t> nodes(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      nodes[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
          static_cast<std::uint32_t>(256 * quantize_channel(counts.at(x, y).r) +
                                     quantize_channel(counts.at(x, y).g));
  return nodes_picture(nodes, width, height);
}

}  // namespace gfxlab::ray_tracing

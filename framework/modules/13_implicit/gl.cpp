// Module 13's GL version (see gl.h).
#include "modules/13_implicit/gl.h"

#include <glad/gl.h>

#include <glm/geometric.hpp>
#include <map>
#include <numeric>

#include "gl/shader.h"
#include "gl/vertex_buffer.h"
#include "module_api/gl_session.h"
#include "module_api/implementation.h"
#include "module_api/module.h"
#include "modules/05_shading/pipeline.h"
#include "scene/objects.h"

namespace gfxlab::implicit {

namespace {

std::map<std::string, std::string> defines(bool steps_view) {
  return {{"MAX_PRIMITIVES", std::to_string(kMaxPrimitives)},
          {"MAX_PROGRAM", std::to_string(kMaxProgram)},
          {"STACK_SIZE", std::to_string(kStackSize)},
          {"MAX_LIGHTS", std::to_string(shading::kMaxLights)},
          {"BLINN_PHONG", "1"},
          {"STEPS_VIEW", steps_view ? "1" : "0"}};
}

/// The preludes: the given uniforms and helpers, module 05's lighting, the student's implicit.glsl.
std::vector<std::string> preludes(const GlFolders& folders) {
  return {shader_file(folders.module, "implicit_given.glsl"), shading::lighting_model_file(folders.shading),
          student_file(folders.module, "implicit.glsl").string()};
}

glm::vec3 f3(const Vec3& v) {
  return glm::vec3(v);
}

void set_tree_uniforms(const ShaderProgram& program, const CsgTree& tree) {
  const int count = static_cast<int>(tree.primitives.size());
  std::vector<int> shape;
  std::vector<glm::vec3> center, size, end;
  std::vector<float> radius, minor, twist, displace, frequency;
  for (const Primitive& p : tree.primitives) {
    shape.push_back(static_cast<int>(p.shape));
    center.push_back(f3(p.center));
    size.push_back(f3(p.shape == Shape::Plane     ? p.normal
                      : p.shape == Shape::Capsule ? p.end_a
                                                  : p.half_size));
    end.push_back(f3(p.end_b));
    radius.push_back(static_cast<float>(p.radius));
    minor.push_back(static_cast<float>(p.minor));
    twist.push_back(static_cast<float>(p.twist));
    displace.push_back(static_cast<float>(p.displace));
    frequency.push_back(static_cast<float>(p.frequency));
  }
  glUniform1i(program.uniform("u_primitive_count"), count);
  if (count > 0) {
    glUniform1iv(program.uniform("u_shape"), count, shape.data());
    glUniform3fv(program.uniform("u_center"), count, &center[0][0]);
    glUniform3fv(program.uniform("u_size"), count, &size[0][0]);
    glUniform3fv(program.uniform("u_end"), count, &end[0][0]);
    glUniform1fv(program.uniform("u_radius"), count, radius.data());
    glUniform1fv(program.uniform("u_minor"), count, minor.data());
    glUniform1fv(program.uniform("u_twist"), count, twist.data());
    glUniform1fv(program.uniform("u_displace"), count, displace.data());
    glUniform1fv(program.uniform("u_frequency"), count, frequency.data());
  }
  const PostfixProgram postfix = postfix_program(tree);
  const int length = static_cast<int>(postfix.codes.size());
  glUniform1i(program.uniform("u_program_length"), length);
  if (length > 0) {
    glUniform1iv(program.uniform("u_program"), length, postfix.codes.data());
    glUniform1fv(program.uniform("u_smoothness"), length, postfix.smoothness.data());
  }
}

void set_march_uniforms(const ShaderProgram& program, const ImplicitSettings& s) {
  glUniform1f(program.uniform("u_tolerance"), static_cast<float>(s.march.tolerance));
  glUniform1f(program.uniform("u_safety"), static_cast<float>(s.march.safety));
  glUniform1i(program.uniform("u_max_steps"), s.march.max_steps);
  glUniform1f(program.uniform("u_shadow_k"), static_cast<float>(s.shadow_k));
  glUniform1f(program.uniform("u_shadow_t_min"), static_cast<float>(s.shadow_t_min));
  glUniform1i(program.uniform("u_shadow_steps"), s.shadow_steps);
  glUniform1f(program.uniform("u_gradient_h"), static_cast<float>(s.gradient_h));
}

void set_surface_uniforms(const ShaderProgram& program, const Scene& scene, const ImplicitScene& implicit,
                          const glm::vec3& eye) {
  glUniform3fv(program.uniform("u_eye"), 1, &eye[0]);
  glUniform3fv(program.uniform("u_kd"), 1, &implicit.color[0]);
  glUniform3fv(program.uniform("u_ka"), 1, &implicit.color[0]);
  glUniform3fv(program.uniform("u_ks"), 1, &implicit.ks[0]);
  glUniform1f(program.uniform("u_shininess"), implicit.shininess);
  glUniform1i(program.uniform("u_has_ambient"), 0);
  shading::set_light_uniforms(program, shading::checked_lights(scene));
}

}  // namespace

void draw_traced_gl(const Scene& scene, const ImplicitScene& implicit, const ImplicitSettings& settings,
                    int width, int height, bool steps_view, GlSession& gl, const GlFolders& folders,
                    StageLog& log) {
  ShaderProgram& program =
      gl.program(shader_file(folders.module, "trace.vert"), shader_file(folders.module, "trace.frag"),
                 defines(steps_view), preludes(folders));
  program.use();
  set_tree_uniforms(program, implicit.tree);
  set_march_uniforms(program, settings);
  const CameraFrame c = camera_frame(scene_camera(scene));
  glUniform3fv(program.uniform("u_camera_eye"), 1, &f3(c.eye)[0]);
  glUniform3fv(program.uniform("u_forward"), 1, &f3(c.forward)[0]);
  glUniform3fv(program.uniform("u_right"), 1, &f3(c.right)[0]);
  glUniform3fv(program.uniform("u_up"), 1, &f3(c.up)[0]);
  glUniform1i(program.uniform("u_orthographic"), c.orthographic ? 1 : 0);
  glUniform1f(program.uniform("u_tan_half_fov_y"), static_cast<float>(c.tan_half_fov_y));
  glUniform1f(program.uniform("u_half_height"), static_cast<float>(c.half_height));
  glUniform1f(program.uniform("u_near"), static_cast<float>(c.near_plane));
  glUniform1f(program.uniform("u_far"), static_cast<float>(c.far_plane));
  glUniform2f(program.uniform("u_window_size"), static_cast<float>(width), static_cast<float>(height));
  glUniform3fv(program.uniform("u_lo"), 1, &f3(implicit.lo)[0]);
  glUniform3fv(program.uniform("u_hi"), 1, &f3(implicit.hi)[0]);
  glUniform3fv(program.uniform("u_background"), 1, &scene.background[0]);
  glUniform1i(program.uniform("u_shadows"), settings.shadows ? 1 : 0);
  glUniform1f(program.uniform("u_reach"), static_cast<float>(glm::length(implicit.hi - implicit.lo)));
  set_surface_uniforms(program, scene, implicit, f3(c.eye));
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDeleteVertexArrays(1, &vao);
  glUseProgram(0);
  log.stage(std::string("gl trace: trace.frag with the student's implicit.glsl (13.5) a pixel, ") +
            std::to_string(implicit.tree.primitives.size()) + " primitives, a postfix program of " +
            std::to_string(postfix_program(implicit.tree).codes.size()) + " entries" +
            (steps_view         ? ", showing the evaluations counted"
             : settings.shadows ? ", soft shadows"
                                : ", no shadows"));
}

void draw_mesh_gl(const Scene& scene, const ImplicitScene& implicit, const ExtractedMesh& mesh, int width,
                  int height, GlSession& gl, const GlFolders& folders, StageLog& log) {
  const std::map<std::string, std::string> d = {{"MAX_LIGHTS", std::to_string(shading::kMaxLights)},
                                                {"BLINN_PHONG", "1"}};
  ShaderProgram& program =
      gl.program(shader_file(folders.module, "mesh.vert"), shader_file(folders.module, "mesh.frag"), d,
                 {shading::lighting_model_file(folders.shading)});
  program.use();
  const Camera camera = scene_camera(scene);
  const glm::mat4 clip = camera.view_projection(static_cast<float>(width) / static_cast<float>(height));
  glUniformMatrix4fv(program.uniform("u_clip_from_world"), 1, GL_FALSE, &clip[0][0]);
  set_surface_uniforms(program, scene, implicit, camera.eye);
  std::vector<float> floats;
  for (std::size_t v = 0; v < mesh.mesh.vertices.size(); ++v) {
    const glm::vec3 p(mesh.mesh.vertices[v]), n(mesh.normals[v]);
    floats.insert(floats.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
  }
  std::vector<std::uint32_t> indices;
  for (const std::array<int, 3>& t : mesh.mesh.triangles)
    for (const int k : t) indices.push_back(static_cast<std::uint32_t>(k));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (!indices.empty()) VertexBuffer(floats, 6, {{0, 3, 0}, {1, 3, 3}}, indices).draw_triangles();
  glUseProgram(0);
  log.stage("gl picture: the CPU's marching-cubes mesh (" + std::to_string(mesh.mesh.triangles.size()) +
            " triangles) by GL's rasteriser, module 05's lighting.glsl");
}

std::vector<ProbeResult> probe_gl(const CsgTree& tree, const ImplicitSettings& settings,
                                  const std::vector<Ray>& probes, GlSession& gl,
                                  const std::string& module_folder) {
  ShaderProgram& program = gl.program(shader_file(module_folder, "probe.vert"),
                                      shader_file(module_folder, "probe.frag"), defines(false),
                                      {shader_file(module_folder, "implicit_given.glsl"),
                                       student_file(module_folder, "implicit.glsl").string()},
                                      {"tf_march", "tf_values", "tf_gradient"});
  program.use();
  set_tree_uniforms(program, tree);
  set_march_uniforms(program, settings);
  std::vector<float> floats;
  for (const Ray& p : probes) {
    const glm::vec3 o(p.origin), d(p.direction);
    floats.insert(floats.end(),
                  {o.x, o.y, o.z, d.x, d.y, d.z, static_cast<float>(p.t_min), static_cast<float>(p.t_max)});
  }
  const auto count = static_cast<GLsizei>(probes.size());
  std::vector<std::uint32_t> every(probes.size());
  std::iota(every.begin(), every.end(), 0u);
  constexpr std::size_t kFloats = 11;  // tf_march (4), tf_values (4), tf_gradient (3)
  std::vector<float> captured(probes.size() * kFloats);
  if (count > 0) {
    const VertexBuffer buffer(floats, 8, {{0, 3, 0}, {1, 3, 3}, {2, 2, 6}}, every);
    GLuint feedback = 0;
    glGenBuffers(1, &feedback);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(captured.size() * sizeof(float)),
                 nullptr, GL_STREAM_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback);
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    buffer.draw_points();
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                       static_cast<GLsizeiptr>(captured.size() * sizeof(float)), captured.data());
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
    glDeleteBuffers(1, &feedback);
  }
  glUseProgram(0);
  std::vector<ProbeResult> out(probes.size());
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const float* c = &captured[i * kFloats];
    out[i].march = glm::vec4(c[0], c[1], c[2], c[3]);
    out[i].distance = c[4];
    out[i].shadow = c[5];
    out[i].gradient = glm::vec3(c[8], c[9], c[10]);
  }
  return out;
}

}  // namespace gfxlab::implicit

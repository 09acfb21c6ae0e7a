// Module 10's GL host code (see gl.h).
#include "modules/10_particles/gl.h"

#include <glad/gl.h>

#include <algorithm>
#include <array>

#include "core/errors.h"
#include "core/timing.h"
#include "gl/buffer_texture.h"
#include "gl/shader.h"
#include "gl/vertex_buffer.h"
#include "module_api/implementation.h"
#include "module_api/module.h"

namespace gfxlab::particles {

namespace {

constexpr int kFloatsPerParticle = 16;  ///< four vec4: x (w: 1 / mass), v, sum x, sum v
const std::vector<std::string> kFeedback = {"tf_x", "tf_v", "tf_sum_x", "tf_sum_v"};

/// The state's texels in the transform feedback layout.
std::vector<float> state_floats(const SimScene& scene, const State& state) {
  std::vector<float> out;
  out.reserve(state.x.size() * kFloatsPerParticle);
  for (std::size_t i = 0; i < state.x.size(); ++i) {
    const bool pinned = scene.system.pinned[i] != 0;
    const glm::vec3 x(state.x[i]), v(state.v[i]);
    const float inverse_mass = pinned ? 0.0f : static_cast<float>(1.0 / scene.system.mass[i]);
    out.insert(out.end(), {x.x, x.y, x.z, inverse_mass, v.x, v.y, v.z, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  }
  return out;
}

State state_of(const std::vector<float>& floats) {
  State s;
  for (std::size_t i = 0; i + kFloatsPerParticle <= floats.size(); i += kFloatsPerParticle) {
    s.x.push_back(Vec3(floats[i], floats[i + 1], floats[i + 2]));
    s.v.push_back(Vec3(floats[i + 4], floats[i + 5], floats[i + 6]));
  }
  return s;
}

/// The spring topology: per particle (first, count) into a list of (other, rest, k, c), each spring
/// at both ends.
struct Topology {
  std::vector<float> adjacency, springs;
};

Topology topology(const System& system) {
  const std::size_t n = system.mass.size();
  std::vector<std::vector<std::array<float, 4>>> at(n);
  for (const Spring& s : system.springs) {
    const auto entry = [&s](int other) {
      return std::array<float, 4>{static_cast<float>(other), static_cast<float>(s.rest_length),
                                  static_cast<float>(s.stiffness), static_cast<float>(s.damping)};
    };
    at[static_cast<std::size_t>(s.a)].push_back(entry(s.b));
    at[static_cast<std::size_t>(s.b)].push_back(entry(s.a));
  }
  Topology t;
  for (const auto& list : at) {
    t.adjacency.insert(t.adjacency.end(),
                       {static_cast<float>(t.springs.size() / 4), static_cast<float>(list.size()), 0, 0});
    for (const auto& e : list) t.springs.insert(t.springs.end(), e.begin(), e.end());
  }
  return t;
}

/// Three GL_ARRAY_BUFFERs of the state layout, each also readable as a buffer texture.
class StateBuffers {
 public:
  explicit StateBuffers(const std::vector<float>& start) {
    glGenBuffers(3, ids_.data());
    for (const GLuint id : ids_) {
      glBindBuffer(GL_ARRAY_BUFFER, id);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(start.size() * sizeof(float)), start.data(),
                   GL_DYNAMIC_COPY);
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    for (const GLuint id : ids_) textures_.push_back(BufferTexture::over(id));
  }
  ~StateBuffers() { glDeleteBuffers(3, ids_.data()); }
  StateBuffers(const StateBuffers&) = delete;
  StateBuffers& operator=(const StateBuffers&) = delete;
  GLuint id(int i) const { return ids_[static_cast<std::size_t>(i)]; }
  const BufferTexture& texture(int i) const { return textures_[static_cast<std::size_t>(i)]; }
  /// Copies buffer `from` into buffer `to` on the GPU.
  void copy(int from, int to, std::size_t floats) const {
    glBindBuffer(GL_COPY_READ_BUFFER, id(from));
    glBindBuffer(GL_COPY_WRITE_BUFFER, id(to));
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0,
                        static_cast<GLsizeiptr>(floats * sizeof(float)));
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
  }
  std::vector<float> read(int i, std::size_t floats) const {
    std::vector<float> out(floats);
    glBindBuffer(GL_ARRAY_BUFFER, id(i));
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(floats * sizeof(float)), out.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return out;
  }

 private:
  std::array<GLuint, 3> ids_{};
  std::vector<BufferTexture> textures_;
};

/// Points attribute `name` at vec4 number `slot` of each particle's record in `buffer` (skipped when
/// the shader does not use it).
void point_attribute(const ShaderProgram& program, const char* name, GLuint buffer, int slot) {
  const GLint location = program.attribute(name);
  if (location < 0) return;
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glEnableVertexAttribArray(static_cast<GLuint>(location));
  glVertexAttribPointer(static_cast<GLuint>(location), 4, GL_FLOAT, GL_FALSE,
                        kFloatsPerParticle * sizeof(float),
                        reinterpret_cast<const void*>(static_cast<std::uintptr_t>(slot * 4 * sizeof(float))));
}

void set_uniforms(const ShaderProgram& program, const SimScene& scene, Integrator integrator, double h) {
  glUniform1i(program.uniform("u_integrator"), static_cast<GLint>(integrator));
  glUniform1f(program.uniform("u_h"), static_cast<float>(h));
  const glm::vec3 g(scene.system.gravity);
  glUniform3fv(program.uniform("u_gravity"), 1, &g[0]);
  glUniform1f(program.uniform("u_drag"), static_cast<float>(scene.system.drag));
  glUniform1i(program.uniform("u_particles"), static_cast<GLint>(scene.start.x.size()));
  const std::size_t count = scene.colliders.size();
  glUniform1i(program.uniform("u_collider_count"), static_cast<GLint>(count));
  for (std::size_t i = 0; i < count; ++i) {
    const Collider& c = scene.colliders[i].collider;
    const std::string at = std::string("[").append(std::to_string(i)).append("]");
    const glm::vec3 point(c.point), normal(c.normal);
    glUniform1i(program.uniform(("u_collider_shape" + at).c_str()),
                c.shape == Collider::Shape::Plane ? 0 : 1);
    glUniform3fv(program.uniform(("u_collider_point" + at).c_str()), 1, &point[0]);
    glUniform3fv(program.uniform(("u_collider_normal" + at).c_str()), 1, &normal[0]);
    glUniform1f(program.uniform(("u_collider_radius" + at).c_str()), static_cast<float>(c.radius));
    glUniform1f(program.uniform(("u_collider_restitution" + at).c_str()), static_cast<float>(c.restitution));
    glUniform1f(program.uniform(("u_collider_friction" + at).c_str()), static_cast<float>(c.friction));
  }
}

}  // namespace

Trajectory run_gl(const SimScene& scene, Integrator integrator, double h, long long steps,
                  const Trajectory* from, GlSession& gl, const std::string& module_folder) {
  const int stages = gl_stages(integrator);
  if (stages == 0)
    throw UsageError(std::string("the GL version runs the explicit integrators (10.6); ") +
                     integrator_name(integrator) + " is CPU only");
  Trajectory run = from ? *from : Trajectory{};
  if (!from) {
    run.state = scene.start;
    run.h = h;
    run.energy_times.push_back(0.0f);
    run.energy.push_back(static_cast<float>(energy(scene.system, scene.start)));
  }
  if (run.blow_up || run.steps >= steps) return run;

  const std::map<std::string, std::string> defines = {{"MAX_COLLIDERS", std::to_string(kMaxColliders)},
                                                      {"COINCIDENT", glsl_float(kCoincident)}};
  ShaderProgram& program = gl.program(student_file(module_folder, "particles.vert").string(),
                                      shader_file(module_folder, "particles_feedback.frag"), defines,
                                      {shader_file(module_folder, "particles_given.glsl")}, kFeedback);
  program.use();
  set_uniforms(program, scene, integrator, h);
  const Topology t = scene.system.springs.empty() ? Topology{} : topology(scene.system);
  const BufferTexture adjacency(t.adjacency), springs(t.springs);
  adjacency.bind(program, "u_adjacency", 1);
  springs.bind(program, "u_springs", 2);
  const std::size_t floats = scene.start.x.size() * kFloatsPerParticle;
  const StateBuffers buffers(state_floats(scene, run.state));
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glEnable(GL_RASTERIZER_DISCARD);
  const auto n = static_cast<GLsizei>(scene.start.x.size());
  const StateBounds bounds = state_bounds(scene);
  const long long stride = std::max<long long>(1, steps_for(scene, h, scene.end_time) / 1024);
  constexpr int start = 0;  // buffer 0 holds the step's start; the stages ping-pong between 1 and 2
  Stopwatch watch;
  for (long long step = run.steps; step < steps;) {
    int probe = start;
    for (int stage = 0; stage < stages; ++stage) {
      const int out = probe == 1 ? 2 : 1;
      glUniform1i(program.uniform("u_stage"), stage);
      point_attribute(program, "a_start_x", buffers.id(start), 0);
      point_attribute(program, "a_start_v", buffers.id(start), 1);
      point_attribute(program, "a_sum_x", buffers.id(probe), 2);
      point_attribute(program, "a_sum_v", buffers.id(probe), 3);
      buffers.texture(probe).bind(program, "u_probe", 0);
      glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers.id(out));
      glBeginTransformFeedback(GL_POINTS);
      glDrawArrays(GL_POINTS, 0, n);
      glEndTransformFeedback();
      glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
      probe = out;
    }
    buffers.copy(probe, start, floats);  // the end of the step is the next one's start
    ++step;
    const bool sample = step % stride == 0;
    if (step % kGlCheckEvery != 0 && step != steps && !sample) continue;
    const State now = state_of(buffers.read(start, floats));
    if (const std::optional<std::string> quantity = out_of_bounds(now, bounds)) {
      run.blow_up = BlowUp{step, *quantity};
      break;
    }
    run.state = now;
    run.steps = step;
    if (sample) {
      run.energy_times.push_back(static_cast<float>(static_cast<double>(step) * h));
      run.energy.push_back(static_cast<float>(energy(scene.system, now)));
    }
  }
  run.step_ms += watch.elapsed_ms();
  glDisable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(0);
  glDeleteVertexArrays(1, &vao);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  for (int unit = 2; unit >= 0; --unit) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_BUFFER, 0);
  }
  glUseProgram(0);
  return run;
}

std::shared_ptr<const Trajectory> simulate_gl(const SimScene& scene, Integrator integrator, double h,
                                              double time, GlSession& gl, const std::string& module_folder,
                                              StageLog& log, bool reuse) {
  static RecentRuns recent;
  const std::string key =
      RecentRuns::key(scene, integrator, h, student_file(module_folder, "particles.vert").string());
  const long long target = steps_for(scene, h, time);
  const std::shared_ptr<const Trajectory> earlier = reuse ? recent.earlier(key, target) : nullptr;
  auto run =
      std::make_shared<Trajectory>(run_gl(scene, integrator, h, target, earlier.get(), gl, module_folder));
  recent.keep(key, run);
  const double taken = static_cast<double>(run->steps);
  log.stage(
      std::string("gl ") + integrator_name(integrator) + ": particles.vert by transform feedback, " +
      std::to_string(gl_stages(integrator)) + " draw(s) a step, " + std::to_string(run->steps) +
      " steps of h = " + rounded_text(h) + " s" +
      (run->steps > 0 ? ", " + rounded_text(run->step_ms * 1000.0 / taken) + " us a step" : std::string()) +
      (scene.system.springs.empty() ? ", no spring topology" : ", spring topology in a buffer texture"));
  if (run->blow_up)
    log.stage("blow-up found at step " + std::to_string(run->blow_up->step) + " (checked every " +
              std::to_string(kGlCheckEvery) + "): " + run->blow_up->quantity + "; showing step " +
              std::to_string(run->steps));
  return run;
}

void draw_mesh_gl(const SimScene& scene, const DrawMesh& mesh, int x, int y, int width, int height,
                  GlSession& gl, const std::string& module_folder) {
  ShaderProgram& program = gl.program(shader_file(module_folder, "particles_draw.vert"),
                                      shader_file(module_folder, "particles_draw.frag"));
  program.use();
  const glm::mat4 clip = scene.camera.view_projection(static_cast<float>(width) / static_cast<float>(height));
  glUniformMatrix4fv(program.uniform("u_clip_from_world"), 1, GL_FALSE, &clip[0][0]);
  std::vector<float> floats;
  floats.reserve(mesh.positions.size() * 9);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    for (const glm::vec3& v : {mesh.positions[i], mesh.normals[i], mesh.colors[i]})
      floats.insert(floats.end(), {v.x, v.y, v.z});
  const VertexBuffer buffer(floats, 9, {{0, 3, 0}, {1, 3, 3}, {2, 3, 6}}, mesh.indices);
  glViewport(x, y, width, height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  buffer.draw_triangles();
  glUseProgram(0);
}

}  // namespace gfxlab::particles

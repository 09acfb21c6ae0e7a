// Module 10's CPU side: the simulation loop, its bounds, and the state's picture (see pipeline.h).
#include "modules/10_particles/pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "core/timing.h"
#include "modules/software_pipeline/pipeline.h"
#include "scene/shapes.h"

namespace gfxlab::particles {

namespace {

constexpr std::size_t kEnergySamples = 1024;  ///< about this many energy samples over the end time
const glm::vec3 kLightDirection = glm::normalize(glm::vec3(0.4f, 0.8f, 0.5f));
constexpr float kAmbient = 0.25f;
const glm::vec3 kPinnedColor(0.25f), kSpringColor(0.7f), kPlaneColor(0.55f, 0.55f, 0.5f),
    kSphereColor(0.35f, 0.5f, 0.8f);

/// One step of `integrator` on the student's code; throws when the step changed the particle count.
void student_step(const SimScene& scene, Integrator integrator, const Acceleration& acceleration,
                  State& state, double h, Trajectory& run) {
  const std::size_t n = state.x.size();
  if (const ExplicitStep step = explicit_step(integrator)) {
    step(acceleration, state, h);
  } else {
    const CgResult cg = backward_euler_step(scene.system, state, h, scene.cg);
    run.cg_iterations = std::max(run.cg_iterations, cg.iterations);
    run.cg_unconverged += cg.converged ? 0 : 1;
  }
  if (state.x.size() != n || state.v.size() != n)
    throw std::runtime_error(std::string(integrator_name(integrator)) +
                             " step changed the particle count from " + std::to_string(n) + " to " +
                             std::to_string(state.x.size()));
}

void sample_energy(const SimScene& scene, Trajectory& run) {
  run.energy_times.push_back(static_cast<float>(static_cast<double>(run.steps) * run.h));
  run.energy.push_back(static_cast<float>(energy(scene.system, run.state)));
}

/// Advances `run` to `target` steps (or a blow-up).
void advance(const SimScene& scene, Integrator integrator, Trajectory& run, long long target) {
  const StateBounds bounds = state_bounds(scene);
  const Acceleration acceleration = system_acceleration(scene.system);
  const std::vector<Collider> colliders = scene.contract_colliders();
  const long long total = steps_for(scene, run.h, scene.end_time);
  const long long stride = std::max<long long>(1, total / static_cast<long long>(kEnergySamples));
  if (run.steps == 0 && run.energy.empty()) sample_energy(scene, run);
  Stopwatch watch;
  while (run.steps < target && !run.blow_up) {
    State next = run.state;
    student_step(scene, integrator, acceleration, next, run.h, run);
    if (!colliders.empty()) resolve_collisions(colliders, scene.system, run.state.x, next);
    if (const std::optional<std::string> quantity = out_of_bounds(next, bounds)) {
      run.blow_up = BlowUp{run.steps + 1, *quantity};
      break;
    }
    run.state = std::move(next);
    ++run.steps;
    if (run.steps % stride == 0) sample_energy(scene, run);
  }
  run.step_ms += watch.elapsed_ms();
}

/// Appends a triangle mesh (positions, normals) moved by `offset` with one colour.
void append(DrawMesh& out, const Mesh& mesh, glm::vec3 offset, glm::vec3 color) {
  const auto base = static_cast<std::uint32_t>(out.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    out.positions.push_back(mesh.positions[i] + offset);
    out.normals.push_back(mesh.normals[i]);
    out.colors.push_back(color);
  }
  for (const std::uint32_t i : mesh.indices) out.indices.push_back(base + i);
}

/// A three-sided prism of radius r from a to b (a spring), its sides facing out.
void append_rod(DrawMesh& out, glm::vec3 a, glm::vec3 b, float r, glm::vec3 color) {
  const glm::vec3 d = b - a;
  const float length = glm::length(d);
  if (!(length > 1e-6f) || !std::isfinite(length)) return;
  const glm::vec3 u = d / length;
  const glm::vec3 helper = std::abs(u.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 e1 = glm::normalize(glm::cross(u, helper)), e2 = glm::cross(u, e1);
  for (int side = 0; side < 3; ++side) {
    const float t0 = 2.0943951f * static_cast<float>(side), t1 = t0 + 2.0943951f;
    const glm::vec3 n0 = std::cos(t0) * e1 + std::sin(t0) * e2, n1 = std::cos(t1) * e1 + std::sin(t1) * e2;
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    for (const glm::vec3& p : {a + r * n0, a + r * n1, b + r * n1, b + r * n0}) out.positions.push_back(p);
    for (const glm::vec3& n : {n0, n1, n1, n0}) out.normals.push_back(n);
    for (int k = 0; k < 4; ++k) out.colors.push_back(color);
    out.indices.insert(out.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
}

void append_plane(DrawMesh& out, const SceneCollider& c) {
  const glm::vec3 n(c.collider.normal), p(c.collider.point);
  const glm::vec3 helper = std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 e1 = glm::normalize(glm::cross(n, helper)) * static_cast<float>(c.size);
  const glm::vec3 e2 = glm::cross(n, e1);
  const auto base = static_cast<std::uint32_t>(out.positions.size());
  for (const glm::vec3& q : {p - e1 - e2, p + e1 - e2, p + e1 + e2, p - e1 + e2}) {
    out.positions.push_back(q);
    out.normals.push_back(n);
    out.colors.push_back(kPlaneColor);
  }
  out.indices.insert(out.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void append_cloth(DrawMesh& out, const SimScene& scene, const State& state) {
  const ClothGrid& grid = scene.cloth;
  const auto first = static_cast<std::size_t>(grid.first),
             n = static_cast<std::size_t>(grid.columns * grid.rows);
  const std::vector<Vec3> x(state.x.begin() + static_cast<std::ptrdiff_t>(first),
                            state.x.begin() + static_cast<std::ptrdiff_t>(first + n));
  const std::vector<int> triangles = cloth_triangles(grid.columns, grid.rows);
  std::vector<glm::vec3> normals = vertex_normals(x, triangles);  // 10.5
  normals.resize(n, glm::vec3(0.0f, 0.0f, 1.0f));                 // a wrong count still draws
  const auto base = static_cast<std::uint32_t>(out.positions.size());
  for (std::size_t i = 0; i < n; ++i) {
    out.positions.push_back(glm::vec3(x[i]));
    const glm::vec3 normal = normals[i];
    out.normals.push_back(std::isfinite(normal.x + normal.y + normal.z) ? normal : glm::vec3(0.0f));
    out.colors.push_back(scene.color);
  }
  for (const int i : triangles) out.indices.push_back(base + static_cast<std::uint32_t>(i));
}

}  // namespace

Acceleration system_acceleration(const System& system) {
  return [&system](const State& state, std::vector<Vec3>& a) {
    accumulate_forces(system, state, a);
    a.resize(system.mass.size(), Vec3(0.0));
    for (std::size_t i = 0; i < a.size(); ++i) {
      const bool pinned = i < system.pinned.size() && system.pinned[i];
      a[i] = pinned ? Vec3(0.0) : a[i] / system.mass[i];
    }
  };
}

StateBounds state_bounds(const SimScene& scene) {
  Vec3 lo(1e300), hi(-1e300);
  double fastest = 0.0;
  for (std::size_t i = 0; i < scene.start.x.size(); ++i) {
    lo = glm::min(lo, scene.start.x[i]);
    hi = glm::max(hi, scene.start.x[i]);
    fastest = std::max(fastest, glm::length(scene.start.v[i]));
  }
  const double extent = std::max(1.0, glm::length(hi - lo)), t = scene.end_time;
  const double g = glm::length(scene.system.gravity);
  StateBounds b;
  b.center = 0.5 * (lo + hi);
  b.reach = 1e3 * extent + fastest * t + 0.5 * g * t * t;
  b.speed = 1e3 * extent + fastest + g * t;
  return b;
}

std::optional<std::string> out_of_bounds(const State& state, const StateBounds& bounds) {
  for (std::size_t i = 0; i < state.x.size(); ++i) {
    const std::string who = " of particle " + std::to_string(i);
    const Vec3 x = state.x[i], v = state.v[i];
    if (!std::isfinite(x.x + x.y + x.z)) return "position" + who + " (not finite)";
    if (!std::isfinite(v.x + v.y + v.z)) return "velocity" + who + " (not finite)";
    const double distance = glm::length(x - bounds.center), speed = glm::length(v);
    if (!(distance <= bounds.reach))
      return "position" + who + " (" + rounded_text(distance) + " m from the start, bound " +
             rounded_text(bounds.reach) + ")";
    if (!(speed <= bounds.speed))
      return "speed" + who + " (" + rounded_text(speed) + " m/s, bound " + rounded_text(bounds.speed) + ")";
  }
  return std::nullopt;
}

long long steps_for(const SimScene& scene, double h, double time) {
  const double t = std::clamp(time, 0.0, scene.end_time);
  return static_cast<long long>(std::llround(t / h));
}

std::string rounded_text(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string exact_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

double step_of(const SimScene& scene, const SimSetup& setup) {
  return std::ldexp(scene.h, -setup.halvings);
}

std::vector<SampledState> run_cpu_samples(const SimScene& scene, Integrator integrator, double h,
                                          long long steps, long long every) {
  Trajectory run;
  run.state = scene.start;
  run.h = h;
  std::vector<SampledState> out;
  every = std::max<long long>(1, every);
  while (true) {
    out.push_back({run.steps, run.state, energy(scene.system, run.state)});
    if (run.steps >= steps || run.blow_up) break;
    advance(scene, integrator, run, std::min(steps, run.steps + every));
  }
  return out;
}

Trajectory run_cpu(const SimScene& scene, Integrator integrator, double h, long long steps) {
  Trajectory run;
  run.state = scene.start;
  run.h = h;
  advance(scene, integrator, run, steps);
  return run;
}

ExplicitStep explicit_step(Integrator integrator) {
  switch (integrator) {
    case Integrator::ExplicitEuler:
      return explicit_euler_step;
    case Integrator::SymplecticEuler:
      return symplectic_euler_step;
    case Integrator::VelocityVerlet:
      return velocity_verlet_step;
    case Integrator::Rk4:
      return rk4_step;
    case Integrator::BackwardEuler:
      break;
  }
  return nullptr;
}

std::string RecentRuns::key(const SimScene& scene, Integrator integrator, double h,
                            const std::string& extra) {
  return scene.key + "\n" + integrator_name(integrator) + "/" + exact_text(h) + "/" + extra;
}

std::shared_ptr<const Trajectory> RecentRuns::earlier(const std::string& key, long long steps) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [k, run] : runs_)
    if (k == key && (run->steps <= steps || (run->blow_up && run->blow_up->step <= steps))) return run;
  return nullptr;
}

void RecentRuns::keep(const std::string& key, std::shared_ptr<const Trajectory> run) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::erase_if(runs_, [&](const auto& entry) { return entry.first == key; });
  runs_.insert(runs_.begin(), {key, std::move(run)});
  if (runs_.size() > 6) runs_.pop_back();
}

std::shared_ptr<const Trajectory> simulate_cpu(const SimScene& scene, Integrator integrator, double h,
                                               double time, StageLog& log, bool reuse) {
  static RecentRuns recent;
  const std::string key = RecentRuns::key(scene, integrator, h);
  const long long target = steps_for(scene, h, time);
  const std::shared_ptr<const Trajectory> earlier = reuse ? recent.earlier(key, target) : nullptr;
  auto run = std::make_shared<Trajectory>(earlier ? *earlier : Trajectory{});
  if (!earlier) {
    run->state = scene.start;
    run->h = h;
  }
  advance(scene, integrator, *run, target);  // nothing to do when it already ended there or blew up
  recent.keep(key, run);
  const double taken = static_cast<double>(run->steps);
  log.stage(
      std::string("cpu ") + integrator_name(integrator) + ": " + std::to_string(run->steps) +
      " steps of h = " + rounded_text(h) + " s to t = " + rounded_text(taken * h) + " s" +
      (run->steps > 0 ? ", " + rounded_text(run->step_ms * 1000.0 / taken) + " us a step" : std::string()));
  if (run->blow_up)
    log.stage("blow-up at step " + std::to_string(run->blow_up->step) + ": " + run->blow_up->quantity +
              "; showing the last finite state (step " + std::to_string(run->steps) + ")");
  return run;
}

void log_passes(const SimScene& scene, Integrator integrator, StageLog& log) {
  const std::size_t n = scene.start.x.size();
  log.stage("simulation: " + std::to_string(n) + " particles" +
            (scene.cloth.columns > 0 ? " (a " + std::to_string(scene.cloth.columns) + " x " +
                                           std::to_string(scene.cloth.rows) + " cloth)"
                                     : std::string()) +
            ", gravity and drag");
  if (scene.system.springs.empty())
    log.skip("spring forces: none (the scene has no springs)");
  else
    log.stage("spring forces: " + std::to_string(scene.system.springs.size()) + " springs");
  if (scene.colliders.empty())
    log.skip("collisions: none (the scene has no colliders)");
  else
    log.stage("collisions: " + std::to_string(scene.colliders.size()) + " colliders after each step");
  if (integrator == Integrator::BackwardEuler)
    log.stage("backward Euler: a CG solve a step (tolerance " + rounded_text(scene.cg.tolerance) +
              ", at most " + std::to_string(scene.cg.max_iterations) + " iterations)");
  else
    log.skip(std::string("CG solver: none (") + integrator_name(integrator) + " is explicit)");
}

DrawMesh state_mesh(const SimScene& scene, const State& state) {
  DrawMesh out;
  const auto r = static_cast<float>(scene.particle_radius);
  const Mesh ball = make_icosphere(r, 1);
  const std::size_t loose =
      scene.cloth.columns > 0 ? static_cast<std::size_t>(scene.cloth.first) : state.x.size();
  for (std::size_t i = 0; i < state.x.size(); ++i) {
    const bool pinned = scene.system.pinned[i] != 0;
    if (i < loose || pinned) append(out, ball, glm::vec3(state.x[i]), pinned ? kPinnedColor : scene.color);
  }
  for (const Spring& s : scene.system.springs)
    if (static_cast<std::size_t>(s.a) < loose && static_cast<std::size_t>(s.b) < loose)
      append_rod(out, glm::vec3(state.x[static_cast<std::size_t>(s.a)]),
                 glm::vec3(state.x[static_cast<std::size_t>(s.b)]), 0.3f * r, kSpringColor);
  if (scene.cloth.columns > 0) append_cloth(out, scene, state);
  for (const SceneCollider& c : scene.colliders) {
    if (c.collider.shape == Collider::Shape::Plane)
      append_plane(out, c);
    else  // drawn 2% smaller, so what rests on it shows
      append(out, make_icosphere(0.98f * static_cast<float>(c.collider.radius), 3),
             glm::vec3(c.collider.point), kSphereColor);
  }
  return out;
}

glm::vec3 sim_lighting(glm::vec3 color, glm::vec3 normal) {
  const float len2 = glm::dot(normal, normal);
  const glm::vec3 n =
      len2 > 1e-30f && len2 < 3.0e38f ? normal / std::sqrt(len2) : glm::vec3(0.0f, 0.0f, 1.0f);
  return glm::clamp(color * (kAmbient + (1.0f - kAmbient) * std::abs(glm::dot(n, kLightDirection))),
                    glm::vec3(0.0f), glm::vec3(1.0f));
}

void draw_mesh_cpu(const SimScene& scene, const DrawMesh& mesh, Framebuffer& framebuffer, StageLog& log) {
  const int width = framebuffer.width(), height = framebuffer.height();
  if (!framebuffer.depth) framebuffer.depth.emplace(width, height);
  framebuffer.depth->clear(1.0f);
  const PipelineViewport viewport = pipeline_viewport(width, height);
  const glm::mat4 to_clip =
      scene.camera.view_projection(static_cast<float>(width) / static_cast<float>(height));
  std::vector<software::Vertex> vertices(mesh.positions.size());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    vertices[v].clip = to_pipeline_clip(to_clip * glm::vec4(mesh.positions[v], 1.0f), viewport);
    vertices[v].varyings[0] = glm::vec4(mesh.normals[v], 0.0f);
    vertices[v].varyings[1] = glm::vec4(mesh.colors[v], 1.0f);
  }
  software::DrawSettings settings;
  settings.varying_count = 2;
  const software::FragmentShader shader = [](const software::Fragment& f) {
    return Color(sim_lighting(glm::vec3(f.varyings[1]), glm::vec3(f.varyings[0])), 1.0f);
  };
  software::DrawStats stats;
  software::draw(vertices, mesh.indices, viewport, settings, shader, framebuffer, &stats);
  log.stage("cpu picture: " + stats.describe());
}

std::string run_key(const Scene& scene, const ParameterValues& parameters) {
  return sim_scene(scene)->key + "\n" + parameters.summary();
}

namespace {

/// The last render's runs of each version, and which rendered last.
struct RunMemory {
  std::mutex mutex;
  RememberedRuns cpu, gl;
  bool last_was_gl = false;
};

RunMemory& run_memory() {
  static RunMemory memory;
  return memory;
}

}  // namespace

void remember_runs(bool gl, RememberedRuns runs) {
  RunMemory& m = run_memory();
  const std::lock_guard<std::mutex> lock(m.mutex);
  (gl ? m.gl : m.cpu) = std::move(runs);
  m.last_was_gl = gl;
}

RememberedRuns remembered_runs(bool gl) {
  RunMemory& m = run_memory();
  const std::lock_guard<std::mutex> lock(m.mutex);
  return gl ? m.gl : m.cpu;
}

std::shared_ptr<const Trajectory> last_run(const std::string& key) {
  RunMemory& m = run_memory();
  const std::lock_guard<std::mutex> lock(m.mutex);
  const RememberedRuns& r = m.last_was_gl ? m.gl : m.cpu;
  if (r.key != key || r.runs.empty()) return nullptr;
  return r.runs.front();
}

/// The largest distance between two states' positions (m); infinity when their sizes differ.
double position_error(const State& a, const State& b) {
  if (a.x.size() != b.x.size()) return INFINITY;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.x.size(); ++i) worst = std::max(worst, glm::length(a.x[i] - b.x[i]));
  return worst;
}

}  // namespace gfxlab::particles

#pragma once
// Module 10's framework side, shared by its CPU and GL versions, its checks and tests.
//
//   scene --sim_scene (the `simulation` section; the cloth's springs by your 10.5)--> system, start
//   CPU: each step, the integrator (10.2 on system_acceleration, your 10.1; or 10.3's backward Euler),
//        then resolve_collisions (10.4) when the scene has colliders; after each step the state is
//        checked against its bounds (a blow-up stops the run at the last finite state)
//   GL:  particles.vert (10.6, your GLSL) advances every particle by transform feedback, one draw per
//        stage; the state is read back every kGlCheckEvery steps and checked the same way
//   both: the state's picture -- particles, springs, the cloth shaded with your vertex normals (10.5),
//        the colliders -- drawn by the software pipeline (your 02-04) or by GL, fixed lighting

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/stage_log.h"
#include "image/image.h"
#include "module_api/parameters.h"
#include "modules/10_particles/scene.h"

namespace gfxlab::particles {

/// Where and why a run stopped early.
struct BlowUp {
  long long step = 0;    ///< the step whose result left the bounds (1 = the first step)
  std::string quantity;  ///< e.g. "speed of particle 3 (2.1e+05 m/s, bound 1e+04)"
};

/// A simulation run to some time.
struct Trajectory {
  State state;                      ///< the state reached (after a blow-up: the last finite one)
  long long steps = 0;              ///< steps taken
  double h = 0;                     ///< the step
  std::optional<BlowUp> blow_up;    ///< set when the run left its bounds
  std::vector<float> energy_times;  ///< energy samples (s, J): the start, then every few steps
  std::vector<float> energy;
  double step_ms = 0;            ///< run time of all steps taken (for the time per step)
  int cg_iterations = 0;         ///< backward Euler: the most CG iterations a step took
  long long cg_unconverged = 0;  ///< backward Euler: steps whose solve stopped at max_iterations
};

/// The bounds a state must stay in: every coordinate finite, positions within `reach` of the start's
/// bounding box centre, speeds at most `speed` (1000 start extents, at least 1 m, plus how far and
/// fast gravity and the starting speeds carry a particle in the scene's end time).
struct StateBounds {
  Vec3 center{0.0};
  double reach = 1e3;
  double speed = 1e3;
};
StateBounds state_bounds(const SimScene& scene);

/// The first quantity of `state` that is outside `bounds`, or nothing.
std::optional<std::string> out_of_bounds(const State& state, const StateBounds& bounds);

/// Steps to simulate `time` (clamped to [0, end_time]) at step h: round(time / h).
long long steps_for(const SimScene& scene, double h, double time);

/// The student's step function of an explicit integrator (10.2; the table the CPU loop and the
/// checks share), or null for backward Euler (10.3 takes the system itself).
using ExplicitStep = void (*)(const Acceleration& acceleration, State& state, double h);
ExplicitStep explicit_step(Integrator integrator);

/// The last few runs of the CPU or the GL version, by what they were made from, so that a render
/// to a later time continues one (the viewer plays forward one frame at a time). Thread-safe.
class RecentRuns {
 public:
  /// The key of a run: the scene, the integrator, the step (in full) and `extra` (e.g. the shader).
  static std::string key(const SimScene& scene, Integrator integrator, double h,
                         const std::string& extra = "");
  /// The run kept under `key` that ended (or blew up) at or before `steps`, or null.
  std::shared_ptr<const Trajectory> earlier(const std::string& key, long long steps) const;
  /// Keeps `run` under `key` (replacing the one there), forgetting the oldest beyond six.
  void keep(const std::string& key, std::shared_ptr<const Trajectory> run);

 private:
  mutable std::mutex mutex_;
  std::vector<std::pair<std::string, std::shared_ptr<const Trajectory>>> runs_;
};

/// The CPU run of `integrator` at step h to `time`. With `reuse`, continued from the last run of the
/// same scene, integrator and h when that one ended earlier (the viewer plays forward one frame at a
/// time); without, from the start (timed runs). Logs the steps, the time a step and a blow-up.
std::shared_ptr<const Trajectory> simulate_cpu(const SimScene& scene, Integrator integrator, double h,
                                               double time, StageLog& log, bool reuse = true);

/// The same without the cache and the log (tests, checks).
Trajectory run_cpu(const SimScene& scene, Integrator integrator, double h, long long steps);

/// One state of a run: after `step` steps, with its energy (J).
struct SampledState {
  long long step = 0;
  State state;
  double energy = 0;
};

/// The CPU run of `integrator` at step h to `steps` steps, its state every `every` steps: the start,
/// then every `every` steps, then the last (at `steps`, or where it blew up). For `gfxlab render --data`.
std::vector<SampledState> run_cpu_samples(const SimScene& scene, Integrator integrator, double h,
                                          long long steps, long long every);

/// The picture of `state`: particles (pinned ones darker), springs, the cloth and the colliders, as
/// world-space triangles with per-vertex normals and colours.
struct DrawMesh {
  std::vector<glm::vec3> positions, normals, colors;
  std::vector<std::uint32_t> indices;
};
DrawMesh state_mesh(const SimScene& scene, const State& state);

/// The fixed lighting of both versions for a colour and a world normal (two-sided).
glm::vec3 sim_lighting(glm::vec3 color, glm::vec3 normal);

/// Draws `mesh` with the software pipeline into `framebuffer` (its depth buffer is cleared here).
void draw_mesh_cpu(const SimScene& scene, const DrawMesh& mesh, Framebuffer& framebuffer, StageLog& log);

/// For --verbose: the passes a scene needs (springs, collisions, CG) and those it leaves out.
void log_passes(const SimScene& scene, Integrator integrator, StageLog& log);

/// `v` in full precision ("%.17g"), for cache keys (std::to_string keeps six decimals only).
std::string exact_text(double v);

/// `v` to three significant digits, for logs and messages.
std::string rounded_text(double v);

/// The step the parameters ask for: the scene's h / 2^halvings.
double step_of(const SimScene& scene, const SimSetup& setup);

/// The runs of the last render of one version, with what they were made for: the measures that follow
/// a render (CPU against GL, the truth's errors, the viewer's energy plot) read them.
struct RememberedRuns {
  std::string key;                                      ///< run_key of the request
  std::vector<std::shared_ptr<const Trajectory>> runs;  ///< one a pane
  std::vector<std::string> names;                       ///< each run's integrator
};

/// What a render's runs are made for: the simulated scene (sim_scene's key) and the parameters.
std::string run_key(const Scene& scene, const ParameterValues& parameters);
/// Remembers `runs` as the last render of the GL version (`gl`) or of the CPU version.
void remember_runs(bool gl, RememberedRuns runs);
/// The last render's runs of one version (empty when none).
RememberedRuns remembered_runs(bool gl);
/// The first run of the version that rendered last, when made for `key`; else null.
std::shared_ptr<const Trajectory> last_run(const std::string& key);

/// The largest distance between two states' positions (m); infinity when their sizes differ.
double position_error(const State& a, const State& b);

}  // namespace gfxlab::particles

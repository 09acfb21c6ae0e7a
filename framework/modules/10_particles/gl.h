#pragma once
// Module 10's GL host code: the transform feedback loop that runs the student's particles.vert
// (10.6), and the state's picture drawn with the framework's shaders.

#include <string>

#include "core/stage_log.h"
#include "module_api/gl_session.h"
#include "modules/10_particles/pipeline.h"

namespace gfxlab::particles {

/// The GL version reads its state back and checks its bounds every this many steps (a blow-up is
/// reported at the first check that finds it, and the state shown is the check before).
inline constexpr long long kGlCheckEvery = 16;

/// The GL run of an explicit `integrator` at step h for `steps` steps from `from` (a previous GL
/// run of the same scene, integrator and h, or the start when null): every stage one draw of
/// GL_POINTS with the rasterizer off, captured into one of three buffers (start, probe, next).
/// Throws UsageError for backward Euler (CPU only).
Trajectory run_gl(const SimScene& scene, Integrator integrator, double h, long long steps,
                  const Trajectory* from, GlSession& gl, const std::string& module_folder);

/// run_gl to `time`; with `reuse`, continued from the last GL run of the same scene, integrator and
/// h when that ended earlier (as simulate_cpu). Logs what ran.
std::shared_ptr<const Trajectory> simulate_gl(const SimScene& scene, Integrator integrator, double h,
                                              double time, GlSession& gl, const std::string& module_folder,
                                              StageLog& log, bool reuse = true);

/// Draws `mesh` with the framework's particles_draw shaders (module `module_folder`'s) into the bound
/// target's viewport (x, y, width, height) with the depth test.
void draw_mesh_gl(const SimScene& scene, const DrawMesh& mesh, int x, int y, int width, int height,
                  GlSession& gl, const std::string& module_folder);

}  // namespace gfxlab::particles

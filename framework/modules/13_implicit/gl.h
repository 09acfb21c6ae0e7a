#pragma once
// Module 13's GL version: the scene's tree as the uniforms of implicit_given.glsl, the student's
// implicit.glsl (13.5) run per pixel (trace.frag: the picture or the steps view) or per probe
// (probe.vert, read back by transform feedback for the checks and the ground truth), and the
// marching-cubes mesh drawn by GL.

#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "contracts/implicit.h"
#include "core/stage_log.h"
#include "modules/13_implicit/pipeline.h"
#include "modules/13_implicit/scene.h"
#include "scene/scene.h"

namespace gfxlab {
class GlSession;
}

namespace gfxlab::implicit {

/// Where the GL version's shaders are: this module's folder and module 05's (its lighting.glsl).
struct GlFolders {
  std::string module;
  std::string shading;
};

/// Draws the scene by the student's sphere_trace into the bound target (width x height): shaded,
/// or with `steps_view` the evaluations a pixel as steps_picture colours them.
void draw_traced_gl(const Scene& scene, const ImplicitScene& implicit, const ImplicitSettings& settings,
                    int width, int height, bool steps_view, GlSession& gl, const GlFolders& folders,
                    StageLog& log);

/// Draws `mesh` (the CPU's 13.4 mesh) by GL's rasteriser, lit by module 05's lighting.glsl.
void draw_mesh_gl(const Scene& scene, const ImplicitScene& implicit, const ExtractedMesh& mesh, int width,
                  int height, GlSession& gl, const GlFolders& folders, StageLog& log);

/// What the student's implicit.glsl gave for each probe, in float.
struct ProbeResult {
  glm::vec4 march{0.0f};     ///< t, the steps reported, status, the evaluations counted
  float distance = 0;        ///< tree_distance(origin)
  float shadow = 0;          ///< soft_shadow(origin, direction, t_max)
  glm::vec3 gradient{0.0f};  ///< scene_gradient(origin, gradient_h)
};

/// Runs the probes through probe.vert (each a ray: the march along it; its origin, where the value,
/// the gradient and the shadow are taken) with `tree` and `settings` (march, shadow and gradient
/// knobs): the student's implicit.glsl of `module_folder` after implicit_given.glsl (no lighting).
std::vector<ProbeResult> probe_gl(const CsgTree& tree, const ImplicitSettings& settings,
                                  const std::vector<Ray>& probes, GlSession& gl,
                                  const std::string& module_folder);

}  // namespace gfxlab::implicit

// Module 09: the CPU and the GL version pixel for pixel on every bundled scene, for each structure,
// triangle test and guard the GL version runs (the GLSL mirrors the C++ in float).
#include <gtest/gtest.h>

#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

TEST(RayTracingGlMatch, EveryBundledSceneAgreesWithinTwoStepsOnAllButAFewPixels) {
  const std::unique_ptr<Module> module = find_module("09");
  GlSession gl;
  const std::vector<std::vector<std::string>> settings = {{},
                                                          {"accel=none"},
                                                          {"triangle_test=moller_trumbore"},
                                                          {"guard=t_min", "max_depth=8"},
                                                          {"accel=bvh_median"}};
  std::size_t worst = 0;
  for (const std::string& path : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(path));
    for (const std::vector<std::string>& set : settings) {
      ParameterValues params(module->info().parameters);
      for (const std::string& s : set) params.set_assignment(s);
      const RenderOutput cpu = render_cpu(*module, scene, 80, 60, params);
      const RenderOutput on_gl = render_gl(*module, scene, 80, 60, params, gl);
      StageLog log;
      const std::vector<Metric> m = module->metrics({scene, 80, 60, params, log}, cpu.image, on_gl.image);
      const auto over = static_cast<std::size_t>(m.front().value);
      worst = std::max(worst, over);
      EXPECT_LE(over, 12u) << path << " " << (set.empty() ? "defaults" : set.front())
                           << ": pixels over 2 steps";
    }
  }
  std::printf(
      "[ rt       ] CPU vs GL, every bundled scene at 80x60 under 5 settings: at most %zu pixels over 2 "
      "steps apart\n",
      worst);
}

}  // namespace
}  // namespace gfxlab

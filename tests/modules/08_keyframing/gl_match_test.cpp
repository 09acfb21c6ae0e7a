// Module 08: the CPU and the GL version, pose for pose (the GL pose pass against the CPU's
// evaluate_pose) and pixel for pixel, on every bundled scene at several times and methods.
#include <gtest/gtest.h>

#include <cmath>

#include "contracts/keyframing.h"
#include "core/paths.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/08_keyframing/pipeline.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace keyframing;

GlSession& session() {
  static GlSession gl;
  return gl;
}

const std::vector<std::optional<Interpolation>> kMethods = {std::nullopt,
                                                            Interpolation::Step,
                                                            Interpolation::Linear,
                                                            Interpolation::CatmullRom,
                                                            Interpolation::Centripetal,
                                                            Interpolation::CubicSpline};

TEST(KeyframingGlMatch, PoseForPoseTheGlPassAgreesWithTheCpuOnEveryScene) {
  const auto module = find_module("08");
  const std::vector<float> times = {-0.5f, 0.0f, 0.3f, 1.0f, 1.3f, 1.77f, 2.6f, 3.5f, 4.0f, 9.0f};
  double worst = 0, worst_color = 0;
  for (const std::string& path : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(path));
    const PreparedAnimation prepared = prepare_animation(scene, 8);
    const Animation& animation = prepared.animation.animation;
    for (const std::optional<Interpolation>& method : kMethods) {
      const std::vector<glm::vec4> gl = gl_pose_pass(prepared, times, method, session(), "08_keyframing");
      ASSERT_EQ(gl.size(), times.size() * animation.nodes.size() * 5) << path;
      for (std::size_t ti = 0; ti < times.size(); ++ti) {
        const Pose cpu = evaluate_pose(animation, times[ti], method);
        for (std::size_t n = 0; n < animation.nodes.size(); ++n) {
          const std::size_t base = (ti * animation.nodes.size() + n) * 5;
          for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) {
              const double d =
                  std::abs(double{gl[base + static_cast<std::size_t>(c)][r]} - cpu.nodes[n].world[c][r]);
              worst = std::max(worst, d);
              ASSERT_LE(d, 1e-4) << path << " t = " << times[ti] << " node " << animation.nodes[n].name
                                 << " [" << c << "][" << r << "]";
            }
          const glm::vec4 color = cpu.nodes[n].has_color ? cpu.nodes[n].color : glm::vec4(-1.0f);
          for (int k = 0; k < 4; ++k) {
            const double d = std::abs(double{gl[base + 4][k]} - color[k]);
            worst_color = std::max(worst_color, d);
            ASSERT_LE(d, 1e-5) << path << " colour of " << animation.nodes[n].name;
          }
        }
      }
    }
  }
  std::cout << "GL pose pass vs CPU evaluate_pose (float both), every scene, method and 10 times: world "
               "matrices max abs "
            << worst << ", colours " << worst_color << "\n";
}

TEST(KeyframingGlMatch, PixelForPixelOnEveryBundledScene) {
  const auto module = find_module("08");
  for (const std::string& path : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(path));
    for (const char* time : {"0", "1.3", "2.6", "4"}) {
      ParameterValues params(module->info().parameters);
      params.set("time", time);
      const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
      const RenderOutput gl = render_gl(*module, scene, scene.width, scene.height, params, session());
      const ImageDiff diff = compare_images(cpu.image, gl.image, 2);
      const double pixels = static_cast<double>(scene.width) * scene.height;
      std::cout << path << " t = " << time << ": " << diff.differing_pixels << " of " << pixels
                << " pixels differ by more than 2 steps, max " << diff.max_abs_any() << ", mean "
                << diff.mean_abs_rgb() << "\n";
      EXPECT_LE(static_cast<double>(diff.differing_pixels), 0.005 * pixels) << path << " t = " << time;
    }
  }
}

}  // namespace
}  // namespace gfxlab

// Module 05: the CPU version (software pipeline, the student's C++) and the GL version (the
// student's GLSL) agree on every bundled scene in every shading mode and both specular models:
// the same covered pixels, and every channel within kTolerance 8-bit steps, silhouette pixels
// included (both rasterize the same clip positions with the same rules).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

/// The stated bound (shading.h, the README): at most 2/255 per channel.
constexpr int kTolerance = 2;

struct Case {
  const char* scene;
  const char* mode;
  const char* specular;
};

class ShadingGlMatch : public ::testing::TestWithParam<Case> {};

GlSession& session() {
  static GlSession gl;
  return gl;
}

TEST_P(ShadingGlMatch, WithinTwoStepsPerChannel) {
  const Case c = GetParam();
  const Scene scene = load_scene(resolve_path(std::string("data/scenes/05_shading/") + c.scene + ".json"));
  auto module = find_module("05");
  ParameterValues params(module->info().parameters);
  params.set("shading", c.mode);
  params.set("specular", c.specular);
  const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
  const RenderOutput gl = render_gl(*module, scene, scene.width, scene.height, params, session());
  int worst = 0, brightest_cpu = 0, brightest_gl = 0;
  std::size_t over = 0, covered = 0;
  const auto background = [&scene](const Color& p) {
    for (int k = 0; k < 3; ++k)
      if (quantize_channel(p[k]) != quantize_channel(scene.background[k])) return false;
    return true;
  };
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      const Color a = cpu.image.at(x, y), b = gl.image.at(x, y);
      if (!background(a) || !background(b)) ++covered;
      int d = 0;
      for (int k = 0; k < 3; ++k) {
        brightest_cpu = std::max(brightest_cpu, int{quantize_channel(a[k])});
        brightest_gl = std::max(brightest_gl, int{quantize_channel(b[k])});
      }
      for (int k = 0; k < 3; ++k)
        d = std::max(d, std::abs(int{quantize_channel(a[k])} - int{quantize_channel(b[k])}));
      worst = std::max(worst, d);
      if (d > kTolerance) ++over;
    }
  std::printf("[ shading ] %-20s %-8s %-12s covered %5zu  max CPU-GL difference %d steps\n", c.scene, c.mode,
              c.specular, covered, worst);
  // The one exception: shininess 1e4 amplifies llvmpipe's pow (exp2 / log2 approximations) at the
  // peak of the pin-point highlight, where x^10000 changes by a step for x off by 4e-7.
  const std::size_t allowed = std::string(c.scene) == "stability_shininess" ? 2 : 0;
  EXPECT_LE(over, allowed) << c.scene << " " << c.mode << " " << c.specular << ": " << over
                           << " pixels differ by more than " << kTolerance << " steps (worst " << worst
                           << ")";
  EXPECT_GT(covered, 500u);
  // Every scene has a saturated highlight (no vertex colour is brighter than 0.9): two unlit
  // placeholders agree with each other, but not with this.
  EXPECT_GE(brightest_cpu, 250) << "cpu: no highlight, the lighting model is missing";
  EXPECT_GE(brightest_gl, 250) << "gl: no highlight, the lighting model is missing";
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* scene : {"sphere_point", "lights_all_types", "non_uniform_scale", "torus_specular",
                            "stability_shininess", "stability_lights"})
    for (const char* mode : {"flat", "gouraud", "phong"})
      for (const char* specular : {"phong", "blinn_phong"}) out.push_back({scene, mode, specular});
  return out;
}

INSTANTIATE_TEST_SUITE_P(ShadingScenes, ShadingGlMatch, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           std::string name = std::string(param_info.param.scene) + "_" +
                                              param_info.param.mode + "_" + param_info.param.specular;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace gfxlab

// Module 07: the CPU version (software pipeline, the student's C++) and the GL version (the
// student's GLSL) agree on every bundled scene, in both views, for the bias modes and PCF radii:
// both rasterize the same clip positions and read the nearest texel of maps drawn from the same
// light clip positions, so they differ only where float rounding moves a point across a texel's
// depth or edge (shadow boundaries, acne), stated as a bound on the share of differing pixels.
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

/// The stated bound (README): at most 1% of the pixels differ by more than 2 steps in some channel.
constexpr double kMaxShareOver = 0.01;

struct Case {
  const char* scene;
  const char* view;
  const char* bias;
  int pcf;
};

class ShadowMapsGlMatch : public ::testing::TestWithParam<Case> {};

GlSession& session() {
  static GlSession gl;
  return gl;
}

TEST_P(ShadowMapsGlMatch, FewPixelsDiffer) {
  const Case c = GetParam();
  const Scene scene =
      load_scene(resolve_path(std::string("data/scenes/07_shadow_maps/") + c.scene + ".json"));
  auto module = find_module("07");
  ParameterValues params(module->info().parameters);
  params.set("view", c.view);
  params.set("bias", c.bias);
  params.set("pcf_radius", std::to_string(c.pcf));
  const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
  const RenderOutput gl = render_gl(*module, scene, scene.width, scene.height, params, session());
  std::size_t over = 0, dark_cpu = 0;
  int worst = 0;
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      int d = 0;
      for (int k = 0; k < 3; ++k)
        d = std::max(d, std::abs(int{quantize_channel(cpu.image.at(x, y)[k])} -
                                 int{quantize_channel(gl.image.at(x, y)[k])}));
      worst = std::max(worst, d);
      if (d > 2) ++over;
      if (quantize_channel(cpu.image.at(x, y).r) < 128) ++dark_cpu;
    }
  const double share = static_cast<double>(over) / (scene.width * scene.height);
  std::printf("[ shadow_maps ] %-18s %-10s %-13s pcf %d: %4zu pixels over 2 steps (%.3f%%), max %d\n",
              c.scene, c.view, c.bias, c.pcf, over, 100 * share, worst);
  EXPECT_LE(share, kMaxShareOver) << c.scene << " " << c.view << " " << c.bias << " pcf " << c.pcf;
  if (std::string(c.view) == "visibility" && std::string(c.scene) != "no_shadows") {
    EXPECT_GT(dark_cpu, 100u) << "no shadow at all: the shadow test is missing";
  }
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* scene : {"box_sphere_sun", "spot_columns", "grazing_light", "parallel_light",
                            "light_inside_box", "extreme_near_far", "no_shadows"})
    for (const char* view : {"shaded", "visibility"}) out.push_back({scene, view, "slope_scaled", 1});
  for (const char* bias : {"none", "constant", "normal_offset"})
    for (int pcf : {0, 3}) {
      out.push_back({"box_sphere_sun", "visibility", bias, pcf});
      out.push_back({"spot_columns", "visibility", bias, pcf});
    }
  return out;
}

INSTANTIATE_TEST_SUITE_P(ShadowMapsScenes, ShadowMapsGlMatch, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           std::string name = std::string(param_info.param.scene) + "_" +
                                              param_info.param.view + "_" + param_info.param.bias + "_pcf" +
                                              std::to_string(param_info.param.pcf);
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace gfxlab

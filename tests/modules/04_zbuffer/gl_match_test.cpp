// Module 04: the CPU and GL z-buffers show the same surface at every pixel of every bundled scene,
// for every depth format, except where the front two surfaces tie within the format's resolution
// (zbuffer_truth.h states the rule); colours agree within one 8-bit step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/04_zbuffer/pipeline.h"
#include "modules/04_zbuffer/truth.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace zbuffer;

struct Case {
  const char* scene;
  const char* format;
};

class ZbufferGlMatch : public ::testing::TestWithParam<Case> {};

GlSession& session() {
  static GlSession gl;
  return gl;
}

TEST_P(ZbufferGlMatch, SameSurfaceExceptAtTies) {
  const Case c = GetParam();
  const Scene scene = load_scene(resolve_path(std::string("data/scenes/04_zbuffer/") + c.scene));
  auto module = find_module("04");
  ParameterValues params(module->info().parameters);
  params.set("depth_format", c.format);
  const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
  const RenderOutput gl = render_gl(*module, scene, scene.width, scene.height, params, session());
  const TrueVisibility truth = true_visibility(scene, scene.width, scene.height, depth_setup(params));
  const Agreement a = cpu_gl_agreement(truth, cpu.image, gl.image);
  EXPECT_EQ(a.differing_elsewhere, 0u) << c.scene << " " << c.format << ": " << a.differing << " differing, "
                                       << a.differing_at_ties << " at ties, " << a.ties << " tie pixels";
  std::printf("[ zbuffer ] %-22s %-17s covered %5zu  ties %5zu  differing at ties %5zu  elsewhere %zu\n",
              c.scene, c.format, truth.covered, a.ties, a.differing_at_ties, a.differing_elsewhere);
  EXPECT_GT(truth.covered, 0u);

  // The stored depths agree too: apart from the snapped against unsnapped depth plane (deviation),
  // GL's float rounding, within two of the format's steps.
  ASSERT_TRUE(cpu.depth && gl.depth);
  const DepthFormat format = depth_setup(params).state.format;
  double worst = 0;  // the largest excess, in steps of the format
  for (int y = 0; y < scene.height; ++y)
    for (int x = 0; x < scene.width; ++x) {
      const double dc = cpu.depth->at(x, y), dg = gl.depth->at(x, y);
      const double step = depth_step(format, std::max(dc, dg));
      const double allowed = truth.deviation[static_cast<std::size_t>(y) * scene.width + x];
      worst = std::max(worst, (std::fabs(dc - dg) - allowed) / step);
    }
  std::printf("[ zbuffer ] %-22s %-17s CPU vs GL depth beyond the snap deviation: %.1f steps\n", c.scene,
              c.format, worst);
  EXPECT_LE(worst, 2.0);
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* scene : {"interpenetrating.json", "cyclic.json", "coplanar_1e1.json", "coplanar_1e3.json",
                            "coplanar_1e6.json", "far_range.json"})
    for (const char* format : {"unorm16", "unorm24", "float32", "reversed_float32"})
      out.push_back({scene, format});
  return out;
}

INSTANTIATE_TEST_SUITE_P(ZbufferScenes, ZbufferGlMatch, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           std::string name =
                               std::string(param_info.param.scene) + "_" + param_info.param.format;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace gfxlab

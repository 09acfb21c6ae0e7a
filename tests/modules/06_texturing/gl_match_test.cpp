// Module 06: the CPU version against llvmpipe's sampler on every bundled scene and filter mode,
// within the tolerance stated for each mode (assignments/06_texturing/README.md), at 1, 4 and 16
// samples per pixel on the grazing plane; and the student's pyramid against glGenerateMipmap.
#include <gtest/gtest.h>

#include <cstdio>

#include "contracts/texturing.h"
#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/06_texturing/gl.h"
#include "modules/06_texturing/scene.h"
#include "modules/06_texturing/truth.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace texturing;

GlSession& session() {
  static GlSession gl;
  return gl;
}

/// The stated tolerance of a filter mode: the share of pixels more than 1 and more than 4 steps apart.
struct Tolerance {
  double over_one;   ///< fraction
  double over_four;  ///< fraction
};

Tolerance tolerance(const std::string& filter) {
  if (filter == "nearest")
    return {0.01, 0.01};  // a texel boundary decided differently: a whole step of the checker
  if (filter == "bilinear") return {0.025, 0.015};  // minified far away, a uv rounding apart is another texel
  return {0.05, 0.001};  // llvmpipe's per-quad lambda in fixed point: up to 5 steps
}

struct Case {
  const char* scene;
  const char* filter;
  const char* supersampling;
};

class TexturingGlMatch : public ::testing::TestWithParam<Case> {};

TEST_P(TexturingGlMatch, WithinTheFilterModesTolerance) {
  const Case c = GetParam();
  const Scene scene = load_scene(resolve_path(std::string("data/scenes/06_texturing/") + c.scene + ".json"));
  auto module = find_module("06");
  ParameterValues params(module->info().parameters);
  params.set("filter", c.filter);
  params.set("supersampling", c.supersampling);
  const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
  const RenderOutput gl = render_gl(*module, scene, scene.width, scene.height, params, session());
  const ChannelAgreement a = channel_agreement(cpu.image, gl.image);
  const Tolerance t = tolerance(c.filter);
  std::printf(
      "[ texturing ] %-24s %-9s %2s spp  max %3d steps  over 1: %6.3f%%  over 4: %6.3f%%  mean %.4f\n",
      c.scene, c.filter, c.supersampling, a.max_steps, 100 * a.over_one, 100 * a.over_four, a.mean);
  EXPECT_LE(a.over_one, t.over_one) << c.scene << " " << c.filter;
  EXPECT_LE(a.over_four, t.over_four) << c.scene << " " << c.filter;
  EXPECT_LT(a.mean, 1.5) << c.scene << " " << c.filter;
  // Something was drawn: the image is not the background alone.
  bool drawn = false;
  for (const Color& p : cpu.image.pixels()) drawn = drawn || p != scene.background;
  EXPECT_TRUE(drawn);
}

std::vector<Case> cases() {
  std::vector<Case> out;
  // The stability scenes are not held to it: there llvmpipe's float texel coordinates lose what the
  // CPU's double keeps (uv near 1e6; uv_scale 1e5 on a far plane), so the two pick different texels on
  // purpose; TexturingStability* checks them for NaN and stray reads instead.
  for (const char* scene :
       {"grazing_checker_plane", "projections", "perspective_quad", "wrap_modes", "environment"})
    for (const char* filter : {"nearest", "bilinear", "trilinear"}) out.push_back({scene, filter, "1"});
  for (const char* filter : {"nearest", "bilinear", "trilinear"})
    for (const char* spp : {"4", "16"}) out.push_back({"grazing_checker_plane", filter, spp});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Scenes, TexturingGlMatch, ::testing::ValuesIn(cases()), [](const auto& test_info) {
  return std::string(test_info.param.scene) + "_" + test_info.param.filter + "_" +
         test_info.param.supersampling;
});

Image pattern(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image.at(x, y) = Color(static_cast<float>((x * 37 + y * 11) % 17) / 16.0f,
                             static_cast<float>((x * 5 + y * 23) % 13) / 12.0f, (x + y) % 2 ? 1.0f : 0.0f, 1);
  return quantized(image);
}

TEST(TexturingGlMatchPyramid, AgainstGlGenerateMipmap) {
  session();  // a current context
  struct Size {
    int w, h;
    int max_steps;  // the measured bound
  };
  // Measured: 64x64 0 steps; 16x4 2 (Mesa filters each level from the 8-bit one above, rounding each
  // time, where the pyramid here rounds once); odd sizes differ much more, since Mesa does not use the
  // 3-tap box: 100x37 66, 3x5 81, 1x7 146 steps (reported, not bounded).
  for (const Size s :
       {Size{64, 64, 0}, Size{16, 4, 2}, Size{100, 37, 255}, Size{3, 5, 255}, Size{1, 7, 255}}) {
    const Image base =
        s.w == 64 ? checkerboard({64, 64}, {8, 8}, Color(1), Color(0, 0, 0, 1)) : pattern(s.w, s.h);
    std::vector<Image> pyramid = build_pyramid(base);
    for (Image& level : pyramid) level = quantized(level);
    const MipmapDifference d = generated_mipmap_difference(pyramid);
    std::printf(
        "[ texturing ] pyramid %3dx%-3d vs glGenerateMipmap: %d levels, max %d steps, mean %.3f, over 1 step "
        "%.1f%%\n",
        s.w, s.h, d.levels_compared, d.max_steps, d.mean_steps, 100 * d.over_one);
    EXPECT_EQ(d.levels_compared, static_cast<int>(pyramid.size())) << s.w << "x" << s.h;
    EXPECT_LE(d.max_steps, s.max_steps) << s.w << "x" << s.h;
  }
}

}  // namespace
}  // namespace gfxlab

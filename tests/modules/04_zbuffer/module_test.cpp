// Module 04 unit tests: 04.1 depth test and draw_triangle, 04.2 clear, 04.3 painter's order,
// 04.4 depth formats; the painter's algorithm fails on the cyclic scene where the z-buffer is right.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "contracts/zbuffer.h"
#include "core/paths.h"
#include "image/compare.h"
#include "module_api/render.h"
#include "modules/04_zbuffer/pipeline.h"
#include "modules/04_zbuffer/truth.h"
#include "modules/registry.h"
#include "support/raster_ascii.h"

namespace gfxlab {
namespace {

using namespace zbuffer;

WindowTriangle flat(glm::vec3 a, glm::vec3 b, glm::vec3 c, Color color) {
  WindowTriangle t;
  t.corners[0].position = a, t.corners[1].position = b, t.corners[2].position = c;
  for (WindowVertex& v : t.corners) v.color = color;
  return t;
}

RenderOutput render(const std::string& scene_name, const std::string& method,
                    const std::string& format = "unorm24") {
  const Scene scene = load_scene(resolve_path("data/scenes/04_zbuffer/" + scene_name));
  auto module = find_module("04");
  ParameterValues params(module->info().parameters);
  params.set("method", method);
  params.set("depth_format", format);
  return render_cpu(*module, scene, scene.width, scene.height, params);
}

TEST(ZbufferDepthFormats, FixedPointRoundsToNearestStep) {
  EXPECT_EQ(quantize_depth(0.0f, DepthFormat::Unorm16), 0.0f);
  EXPECT_EQ(quantize_depth(1.0f, DepthFormat::Unorm16), 1.0f);
  EXPECT_FLOAT_EQ(quantize_depth(0.4f / 65535.0f, DepthFormat::Unorm16), 0.0f);
  EXPECT_FLOAT_EQ(quantize_depth(0.6f / 65535.0f, DepthFormat::Unorm16), static_cast<float>(1.0 / 65535.0));
  EXPECT_FLOAT_EQ(quantize_depth(0.6f / 16777215.0f, DepthFormat::Unorm24),
                  static_cast<float>(1.0 / 16777215.0));
  EXPECT_EQ(quantize_depth(1.0f / 3.0f, DepthFormat::Unorm24), static_cast<float>(5592405.0 / 16777215.0));
  // Two depths 1e-6 apart: distinct in 24 bits, the same in 16.
  EXPECT_NE(quantize_depth(0.5f, DepthFormat::Unorm24), quantize_depth(0.500001f, DepthFormat::Unorm24));
  EXPECT_EQ(quantize_depth(0.5f, DepthFormat::Unorm16), quantize_depth(0.500001f, DepthFormat::Unorm16));
}

TEST(ZbufferDepthFormats, ClampsAndStoresNanAsFar) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (DepthFormat f : {DepthFormat::Unorm16, DepthFormat::Unorm24, DepthFormat::Float32}) {
    EXPECT_EQ(quantize_depth(-0.5f, f), 0.0f);
    EXPECT_EQ(quantize_depth(7.0f, f), 1.0f);
    EXPECT_EQ(quantize_depth(nan, f), 1.0f) << depth_format_name(f);
  }
  EXPECT_EQ(quantize_depth(nan, DepthFormat::ReversedFloat32), 0.0f);
  EXPECT_EQ(quantize_depth(1e-30f, DepthFormat::ReversedFloat32), 1e-30f);  // floats keep tiny depths
  EXPECT_EQ(quantize_depth(0.1f, DepthFormat::Float32), 0.1f);
}

TEST(ZbufferDepthTest, EveryComparison) {
  struct Case {
    DepthCompare compare;
    bool less, equal, greater;
  };
  const Case cases[] = {
      {DepthCompare::Never, false, false, false},      {DepthCompare::Less, true, false, false},
      {DepthCompare::Equal, false, true, false},       {DepthCompare::LessEqual, true, true, false},
      {DepthCompare::Greater, false, false, true},     {DepthCompare::NotEqual, true, false, true},
      {DepthCompare::GreaterEqual, false, true, true}, {DepthCompare::Always, true, true, true}};
  for (const Case& c : cases) {
    EXPECT_EQ(depth_test(0.25f, 0.5f, c.compare), c.less);
    EXPECT_EQ(depth_test(0.5f, 0.5f, c.compare), c.equal);
    EXPECT_EQ(depth_test(0.75f, 0.5f, c.compare), c.greater);
  }
}

TEST(ZbufferClear, FarValueOfEachFormat) {
  EXPECT_EQ(clear_depth_value(DepthFormat::Unorm16), 1.0f);
  EXPECT_EQ(clear_depth_value(DepthFormat::Float32), 1.0f);
  EXPECT_EQ(clear_depth_value(DepthFormat::ReversedFloat32), 0.0f);
  DepthBuffer depth(5, 4, 0.25f);
  clear_depth(depth, DepthFormat::ReversedFloat32);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(depth.at(x, y), 0.0f);
}

TEST(ZbufferPainter, BackToFrontStableAndReversed) {
  const auto at = [](float z) { return flat({0, 0, z}, {1, 0, z}, {0, 1, z}, Color(1)); };
  const std::vector<WindowTriangle> t = {at(0.5f), at(0.75f), at(0.25f), at(0.75f)};
  EXPECT_EQ(painters_order(t, false), (std::vector<std::size_t>{1, 3, 0, 2}));
  EXPECT_EQ(painters_order(t, true), (std::vector<std::size_t>{2, 0, 1, 3}));
  EXPECT_TRUE(painters_order({}, false).empty());
}

TEST(ZbufferDrawTriangle, NearerWinsWhateverTheOrderAndDepthIsStored) {
  const WindowTriangle far =
      flat({0.5f, 0.5f, 0.8f}, {9.5f, 0.5f, 0.8f}, {0.5f, 7.5f, 0.8f}, Color(1, 0, 0, 1));
  const WindowTriangle near =
      flat({3.0f, 1.5f, 0.2f}, {9.0f, 7.0f, 0.2f}, {9.0f, 1.5f, 0.2f}, Color(0, 1, 0, 1));
  const DepthState state{DepthFormat::Unorm24, DepthCompare::Less, true};
  Framebuffer a(10, 8, true), b(10, 8, true);
  clear_depth(*a.depth, state.format);
  clear_depth(*b.depth, state.format);
  for (const WindowTriangle* t : {&far, &near}) draw_triangle(*t, state, a, *a.depth);
  for (const WindowTriangle* t : {&near, &far}) draw_triangle(*t, state, b, *b.depth);
  EXPECT_EQ(compare_images(a.color, b.color).differing_pixels, 0u);
  EXPECT_EQ(a.depth->at(7, 3), quantize_depth(0.2f, state.format));  // inside the near triangle
  EXPECT_EQ(a.depth->at(1, 1), quantize_depth(0.8f, state.format));
  EXPECT_EQ(a.depth->at(9, 7), 1.0f);  // uncovered
  EXPECT_EQ(a.color.at(7, 3), Color(0, 1, 0, 1));
  EXPECT_EQ(a.out_of_bounds_writes(), 0u);
}

TEST(ZbufferDrawTriangle, DepthInterpolatedInScreenSpace) {
  // Depth 0 on the left edge, 1 at x = 8: at pixel centre x + 0.5 the depth is (x + 0.5) / 8 (float32).
  WindowTriangle t = flat({0, 0, 0}, {8, 0, 1}, {0, 8, 0}, Color(1));
  t.corners[1].inv_w = 0.01f;  // perspective weights must not touch depth
  Framebuffer fb(8, 8, true);
  clear_depth(*fb.depth, DepthFormat::Float32);
  draw_triangle(t, {DepthFormat::Float32, DepthCompare::Less, true}, fb, *fb.depth);
  for (int x = 0; x < 7; ++x) EXPECT_NEAR(fb.depth->at(x, 0), (x + 0.5) / 8.0, 1e-6) << x;
}

TEST(ZbufferPainter, FailsOnCyclicOverlapWhereTheZbufferIsRight) {
  const Scene scene = load_scene(resolve_path("data/scenes/04_zbuffer/cyclic.json"));
  auto module = find_module("04");
  ParameterValues params(module->info().parameters);
  const TrueVisibility truth = true_visibility(scene, scene.width, scene.height, depth_setup(params));
  const RenderOutput zbuffered = render("cyclic.json", "zbuffer"), painted = render("cyclic.json", "painter");
  EXPECT_EQ(wrong_pixels(truth, zbuffered.image), 0u);
  // One of the three overlaps is wrong whatever the order: a few dozen pixels at 96x96.
  EXPECT_GT(wrong_pixels(truth, painted.image), 20u);
  EXPECT_EQ(truth.ties, 0u);
}

TEST(ZbufferModule, QualityKnobAndGroundTruthUnit) {
  auto module = find_module("04");
  const ModuleInfo& info = module->info();
  EXPECT_EQ(info.quality_knob, "depth_format");
  const Scene scene = load_scene(resolve_path("data/scenes/04_zbuffer/coplanar_1e6.json"));
  ParameterValues params(info.parameters);
  StageLog log;
  const RenderRequest request{scene, scene.width, scene.height, params, log};
  const std::optional<Image> truth = find_truth("04")->image(request);
  ASSERT_TRUE(truth);
  EXPECT_EQ(module->gl_target(request).depth_format, DepthFormat::Unorm24);
  const Metric self = find_truth("04")->error(request, *truth, *truth);
  EXPECT_EQ(self.value, 0.0);
  EXPECT_EQ(self.unit, "% of pixels");
  // unorm24 cannot order quads 5 apart at distance 5000 with near/far 1e6: most pixels wrong.
  const Metric wrong = find_truth("04")->error(request, render("coplanar_1e6.json", "zbuffer").image, *truth);
  EXPECT_GT(wrong.value, 40.0);
  params.set("depth_format", "reversed_float32");
  const RenderRequest reversed{scene, scene.width, scene.height, params, log};
  EXPECT_EQ(find_truth("04")
                ->error(reversed, render("coplanar_1e6.json", "zbuffer", "reversed_float32").image,
                        *find_truth("04")->image(reversed))
                .value,
            0.0);
}

}  // namespace
}  // namespace gfxlab

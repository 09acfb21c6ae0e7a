// The render runner (module_api/render.h): it sets up only what the scene needs, logs it, and times the
// render.
#include "module_api/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "core/paths.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using nlohmann::json;

/// A small 2D scene: three white-to-coloured lines inside a 32x16 framebuffer.
Scene line_scene() {
  return parse_scene(json::parse(R"({
    "size": [32, 16],
    "background": [0, 0, 0],
    "lines": [
      {"from": [1.5, 1.5], "to": [30.5, 1.5], "color": [1, 0, 0]},
      {"from": [2.5, 3.5], "to": [28.5, 14.5], "colors": [[1, 1, 1], [0, 0, 1]]},
      {"from": [16.5, 0.5], "to": [16.5, 15.5], "color": [0, 1, 0]}
    ]
  })"),
                     "lines.json");
}

/// A 3D scene: one (empty) object, so it needs a depth buffer.
Scene object_scene() {
  return parse_scene(json::parse(R"({"size": [8, 6], "objects": [{"shape": "cube"}]})"), "object.json");
}

std::string log_text(const StageLog& log) {
  std::string text;
  for (const StageEntry& e : log.entries()) text += "  " + e.kind + ": " + e.detail + "\n";
  return text;
}

int drawn_pixels(const Image& image, const Color& background) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      for (int k = 0; k < 4; ++k)
        if (quantize_channel(image.at(x, y)[k]) != quantize_channel(background[k])) {
          ++count;
          break;
        }
  return count;
}

class RenderRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    module_ = find_module("01");
    params_ = std::make_unique<ParameterValues>(module_->info().parameters);
  }
  std::unique_ptr<Module> module_;
  std::unique_ptr<ParameterValues> params_;
};

TEST_F(RenderRunner, FindsModule01ByNumberAndSlug) {
  EXPECT_EQ(module_->info().slug, "dda_lines");
  EXPECT_EQ(find_module("dda_lines")->info().number, "01");
  EXPECT_EQ(find_module("1")->info().number, "01");
}

TEST_F(RenderRunner, CpuLineSceneHasNoDepthBuffer) {
  const Scene scene = line_scene();
  const RenderOutput out = render_cpu(*module_, scene, scene.width, scene.height, *params_);
  const std::string log = log_text(out.log);
  EXPECT_FALSE(out.depth.has_value());
  EXPECT_TRUE(out.log.mentions("cpu depth buffer: not allocated")) << log;
  EXPECT_FALSE(out.log.mentions("cpu depth buffer F32")) << log;
  EXPECT_TRUE(out.log.mentions("scene needs: lines")) << log;
  EXPECT_TRUE(out.log.mentions("cpu colour buffer RGBA32F 32x16")) << log;
  EXPECT_TRUE(out.log.mentions("cpu line rasterization: dda (3 lines)")) << log;
  EXPECT_GT(out.milliseconds, 0.0);
  EXPECT_TRUE(std::isfinite(out.milliseconds));
  ASSERT_EQ(out.image.width(), 32);
  ASSERT_EQ(out.image.height(), 16);
  EXPECT_EQ(out.out_of_bounds_writes, 0u);
  EXPECT_GE(drawn_pixels(out.image, scene.background), 29);  // at least the horizontal line
  // The horizontal red line is on row 1.
  EXPECT_EQ(quantize_channel(out.image.at(10, 1).r), 255);
  EXPECT_EQ(quantize_channel(out.image.at(10, 1).g), 0);
}

TEST_F(RenderRunner, GlLineSceneHasNoDepthAttachmentAndNoDepthTest) {
  const Scene scene = line_scene();
  GlSession gl;
  const RenderOutput out = render_gl(*module_, scene, scene.width, scene.height, *params_, gl);
  const std::string log = log_text(out.log);
  EXPECT_FALSE(out.depth.has_value());
  EXPECT_TRUE(out.log.mentions("gl depth attachment: not allocated")) << log;
  EXPECT_TRUE(out.log.mentions("gl depth test: off")) << log;
  EXPECT_FALSE(out.log.mentions("depth attachment unorm")) << log;
  EXPECT_FALSE(out.log.mentions("gl depth test: on")) << log;
  EXPECT_TRUE(out.log.mentions("gl colour attachment RGBA8 32x16")) << log;
  EXPECT_TRUE(out.log.mentions("gl GL_LINES: 3 lines")) << log;
  EXPECT_GT(out.milliseconds, 0.0);
  ASSERT_EQ(out.image.width(), 32);
  ASSERT_EQ(out.image.height(), 16);
  EXPECT_GE(drawn_pixels(out.image, scene.background), 29);
  EXPECT_EQ(quantize_channel(out.image.at(10, 1).r), 255);
  EXPECT_FALSE(has_non_finite(out.image));
}

TEST_F(RenderRunner, CpuObjectSceneGetsADepthBuffer) {
  const Scene scene = object_scene();
  const RenderOutput out = render_cpu(*module_, scene, scene.width, scene.height, *params_);
  const std::string log = log_text(out.log);
  ASSERT_TRUE(out.depth.has_value()) << log;
  EXPECT_EQ(out.depth->width(), 8);
  EXPECT_EQ(out.depth->height(), 6);
  EXPECT_FLOAT_EQ(out.depth->at(0, 0), 1.0f);  // cleared to far
  EXPECT_FLOAT_EQ(out.depth->at(7, 5), 1.0f);
  EXPECT_TRUE(out.log.mentions("cpu depth buffer F32 8x6")) << log;
  EXPECT_FALSE(out.log.mentions("cpu depth buffer: not allocated")) << log;
  EXPECT_TRUE(out.log.mentions("scene needs: depth")) << log;
  EXPECT_GE(out.milliseconds, 0.0);
}

TEST_F(RenderRunner, GlObjectSceneGetsADepthAttachmentAndTheDepthTest) {
  const Scene scene = object_scene();
  GlSession gl;
  const RenderOutput out = render_gl(*module_, scene, scene.width, scene.height, *params_, gl);
  const std::string log = log_text(out.log);
  ASSERT_TRUE(out.depth.has_value()) << log;
  EXPECT_EQ(out.depth->width(), 8);
  EXPECT_EQ(out.depth->height(), 6);
  EXPECT_NEAR(out.depth->at(0, 0), 1.0f, 1e-6f);  // cleared to far
  EXPECT_NEAR(out.depth->at(7, 5), 1.0f, 1e-6f);
  EXPECT_TRUE(out.log.mentions("gl depth attachment unorm24 8x6")) << log;
  EXPECT_TRUE(out.log.mentions("gl depth test: on")) << log;
  EXPECT_FALSE(out.log.mentions("gl depth test: off")) << log;
  EXPECT_FALSE(out.log.mentions("not allocated")) << log;
  EXPECT_GT(out.milliseconds, 0.0);
}

TEST_F(RenderRunner, GlSessionRendersLinesAfterAnObjectScene) {
  // The depth test a 3D render enables must not leak into the next 2D render in the same context.
  GlSession gl;
  const Scene objects = object_scene();
  render_gl(*module_, objects, objects.width, objects.height, *params_, gl);
  const Scene lines = line_scene();
  const RenderOutput out = render_gl(*module_, lines, lines.width, lines.height, *params_, gl);
  EXPECT_FALSE(out.depth.has_value());
  EXPECT_GE(drawn_pixels(out.image, lines.background), 29);
}

TEST_F(RenderRunner, RequestedSizeOverridesTheScene) {
  const Scene scene = line_scene();
  const RenderOutput out = render_cpu(*module_, scene, 20, 10, *params_);
  EXPECT_EQ(out.image.width(), 20);
  EXPECT_EQ(out.image.height(), 10);
  EXPECT_TRUE(out.log.mentions("cpu colour buffer RGBA32F 20x10"));
}

/// Every bundled scene of module 01, every CPU algorithm: nothing written outside the framebuffer, no NaN.
class BundledScenes : public RenderRunner, public ::testing::WithParamInterface<std::string> {};

TEST_P(BundledScenes, CpuWritesOnlyInsideTheFramebufferAndNoNaN) {
  const ModuleInfo& info = module_->info();
  ASSERT_EQ(info.scenes.size(), 6u);
  params_->set("algorithm", GetParam());
  for (const std::string& file : info.scenes) {
    SCOPED_TRACE(file + " with " + GetParam());
    const Scene scene = load_scene(resolve_path(file));
    const RenderOutput out = render_cpu(*module_, scene, scene.width, scene.height, *params_);
    EXPECT_EQ(out.out_of_bounds_writes, 0u) << log_text(out.log);
    EXPECT_FALSE(out.log.mentions("outside the framebuffer")) << log_text(out.log);
    EXPECT_FALSE(has_non_finite(out.image));
    EXPECT_FALSE(out.depth.has_value());
    EXPECT_GT(drawn_pixels(out.image, scene.background), 0);
  }
}

TEST_P(BundledScenes, CpuAtAnotherSizeStillWritesOnlyInside) {
  // Smaller than every scene (lines now reach beyond the border) and larger than every scene.
  params_->set("algorithm", GetParam());
  for (const std::string& file : module_->info().scenes) {
    const Scene scene = load_scene(resolve_path(file));
    for (const auto& [w, h] : {std::pair{37, 23}, std::pair{400, 333}}) {
      SCOPED_TRACE(file + " with " + GetParam() + " at " + std::to_string(w) + "x" + std::to_string(h));
      const RenderOutput out = render_cpu(*module_, scene, w, h, *params_);
      EXPECT_EQ(out.out_of_bounds_writes, 0u) << log_text(out.log);
      EXPECT_FALSE(has_non_finite(out.image));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Algorithms, BundledScenes, ::testing::Values("dda", "bresenham", "diamond"));

TEST_F(RenderRunner, GlOnEveryBundledSceneHasNoNaNAndTheSceneSize) {
  GlSession gl;
  for (const std::string& file : module_->info().scenes) {
    SCOPED_TRACE(file);
    const Scene scene = load_scene(resolve_path(file));
    const RenderOutput out = render_gl(*module_, scene, scene.width, scene.height, *params_, gl);
    EXPECT_EQ(out.image.width(), scene.width);
    EXPECT_EQ(out.image.height(), scene.height);
    EXPECT_FALSE(has_non_finite(out.image));
    EXPECT_FALSE(out.depth.has_value());
    EXPECT_TRUE(out.log.mentions("gl depth test: off"));
  }
}

}  // namespace
}  // namespace gfxlab

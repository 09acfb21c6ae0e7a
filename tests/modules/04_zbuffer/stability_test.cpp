// Module 04 stability suite: NaN depth, everything behind the camera, near/far 1e6, coincident
// triangles under Less and LessEqual, huge triangles. No crash, no write outside, no NaN pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "contracts/zbuffer.h"
#include "core/paths.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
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

Scene objects_scene(const std::string& objects, const std::string& camera) {
  return parse_scene(
      nlohmann::json::parse(R"({"size": [32, 32], "camera": )" + camera + R"(, "objects": )" + objects + "}"),
      "stability.json");
}

RenderOutput cpu(const Scene& scene, const std::string& format = "unorm24",
                 const std::string& compare = "nearer") {
  auto module = find_module("04");
  ParameterValues params(module->info().parameters);
  params.set("depth_format", format);
  params.set("compare", compare);
  RenderOutput out = render_cpu(*module, scene, scene.width, scene.height, params);
  EXPECT_EQ(out.out_of_bounds_writes, 0u);
  EXPECT_FALSE(has_non_finite(out.image));
  return out;
}

TEST(ZbufferStability, NanDepthFailsAgainstEveryStoredDepth) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const WindowTriangle t = flat({0, 0, nan}, {8, 0, nan}, {0, 8, nan}, Color(1));
  for (DepthFormat f :
       {DepthFormat::Unorm16, DepthFormat::Unorm24, DepthFormat::Float32, DepthFormat::ReversedFloat32}) {
    Framebuffer fb(8, 8, true);
    clear_depth(*fb.depth, f);
    const DepthCompare nearer =
        f == DepthFormat::ReversedFloat32 ? DepthCompare::Greater : DepthCompare::Less;
    draw_triangle(t, {f, nearer, true}, fb, *fb.depth);  // NaN is stored as far: it never passes "nearer"
    EXPECT_TRUE(testing::drawn_rows(fb.color) == testing::drawn_rows(Image(8, 8))) << depth_format_name(f);
    EXPECT_FALSE(has_non_finite(fb.color));
  }
}

TEST(ZbufferStability, NonFiniteVerticesAreDroppedWithAMessage) {
  // Finite in the file, infinite after the vertex stage (float overflow in the model matrix).
  const Scene scene = objects_scene(
      R"([{"shape": "triangles", "positions": [[0, 0, 0], [1e30, 0, 0], [0, 1, 0]], "scale": 1e10},
          {"shape": "triangles", "positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]]}])",
      "{}");
  const RenderOutput out = cpu(scene);
  bool named = false;
  for (const auto& entry : out.log.entries())
    named = named || entry.detail.find("triangle 0 skipped") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(ZbufferStability, EverythingBehindTheCameraDrawsNothing) {
  const Scene scene = objects_scene(R"([{"shape": "cube", "size": 2, "translate": [0, 0, 10]}])",
                                    R"({"eye": [0, 0, 0], "target": [0, 0, -1]})");
  for (const char* format : {"unorm24", "reversed_float32"}) {
    const RenderOutput out = cpu(scene, format);
    EXPECT_EQ(compare_images(out.image, Image(32, 32)).differing_pixels, 0u) << format;
  }
}

TEST(ZbufferStability, CrossingTheEyePlane) {
  // A plane through the eye: near clipping keeps w > 0; CPU and GL agree outside ties.
  const Scene scene =
      objects_scene(R"([{"shape": "plane", "size": 40, "subdivisions": 1, "color_by": "position"}])",
                    R"({"eye": [0, 0.5, 0], "target": [0, 0, -3], "near": 0.01, "far": 100})");
  auto module = find_module("04");
  GlSession gl;
  for (const char* format : {"unorm16", "unorm24", "float32", "reversed_float32"}) {
    ParameterValues params(module->info().parameters);
    params.set("depth_format", format);
    const RenderOutput c = cpu(scene, format);
    const RenderOutput g = render_gl(*module, scene, 32, 32, params, gl);
    EXPECT_LE(compare_images(c.image, g.image, 1).differing_pixels, 0u) << format;
  }
}

TEST(ZbufferStability, NearFarRatioOfAMillion) {
  const Scene scene = load_scene(resolve_path("data/scenes/04_zbuffer/far_range.json"));
  for (const char* format : {"unorm16", "unorm24", "float32", "reversed_float32"}) cpu(scene, format);
  // Reversed Z keeps the two far quads (2 apart at distance 2000) in order; unorm24 does not.
  auto module = find_module("04");
  ParameterValues params(module->info().parameters);
  params.set("depth_format", "reversed_float32");
  const TrueVisibility truth = true_visibility(scene, scene.width, scene.height, depth_setup(params));
  EXPECT_EQ(wrong_pixels(truth, cpu(scene, "reversed_float32").image), 0u);
  params.set("depth_format", "unorm24");
  const TrueVisibility truth24 = true_visibility(scene, scene.width, scene.height, depth_setup(params));
  EXPECT_GT(wrong_pixels(truth24, cpu(scene, "unorm24").image), 50u);
}

TEST(ZbufferStability, CoincidentTrianglesLessKeepsFirstLessEqualTakesLast) {
  const std::string objects = R"([
    {"shape": "triangles", "positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "color": [1, 0, 0]},
    {"shape": "triangles", "positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "color": [0, 0, 1]}])";
  const Scene scene = objects_scene(objects, "{}");
  auto module = find_module("04");
  GlSession gl;
  for (const char* format : {"unorm16", "unorm24", "float32", "reversed_float32"}) {
    const Image less = cpu(scene, format, "nearer").image,
                less_equal = cpu(scene, format, "nearer_or_equal").image;
    EXPECT_EQ(less.at(16, 14), Color(1, 0, 0, 1)) << format;
    EXPECT_EQ(less_equal.at(16, 14), Color(0, 0, 1, 1)) << format;
    for (const char* compare : {"nearer", "nearer_or_equal"}) {
      ParameterValues params(module->info().parameters);
      params.set("depth_format", format);
      params.set("compare", compare);
      const RenderOutput g = render_gl(*module, scene, 32, 32, params, gl);
      EXPECT_EQ(compare_images(cpu(scene, format, compare).image, g.image, 1).differing_pixels, 0u)
          << format << " " << compare;
    }
  }
}

TEST(ZbufferStability, HugeTriangleIsCutByTheGuardBand) {
  // Corners millions of pixels away: the pipeline cuts the triangle at its guard band first.
  const Scene scene = objects_scene(
      R"([{"shape": "triangles", "positions": [[-1e6, -1e6, -1], [1e6, -1e6, -1], [0, 1e6, -1]]}])",
      R"({"eye": [0, 0, 0], "target": [0, 0, -1], "near": 0.5})");
  const RenderOutput out = cpu(scene);
  EXPECT_EQ(compare_images(out.image, Image(32, 32, Color(1, 1, 1, 1))).differing_pixels, 0u);
}

}  // namespace
}  // namespace gfxlab

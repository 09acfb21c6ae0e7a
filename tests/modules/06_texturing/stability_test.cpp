// Module 06 stability suite: uv near +-1e6, infinite and NaN uv, derivatives 0 and infinite, 1x1, 1xN
// and 3x5 textures, NaN directions. No crash, no NaN pixel, no texel read outside a texture (every
// read goes through Image::at, which throws std::out_of_range: a single stray read fails these
// tests), and the error against the ground truth inside the stated bound.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "contracts/texturing.h"
#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/06_texturing/scene.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace texturing;

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

bool finite(const Color& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

std::size_t non_finite_pixels(const Image& image) {
  std::size_t n = 0;
  for (const Color& c : image.pixels()) n += finite(c) ? 0 : 1;
  return n;
}

TEST(TexturingStability, ExtremeUvOnTinyTexturesReadsOnlyInside) {
  const std::vector<glm::ivec2> sizes = {{1, 1}, {1, 7}, {7, 1}, {3, 5}, {64, 64}};
  const std::vector<float> coordinates = {0,      0.5f, 1,     -1,   1e6f + 0.3f, -1e6f - 0.7f, 1e30f,
                                          -1e30f, kInf, -kInf, kNan, 1e-30f,      0.99999994f};
  std::size_t throws = 0, non_finite = 0, samples = 0;
  for (glm::ivec2 s : sizes) {
    const Image texture = checkerboard(s, s, Color(1, 0.5f, 0.25f, 1), Color(0, 0, 0, 1));
    const std::vector<Image> pyramid = build_pyramid(texture);
    for (WrapMode wrap : {WrapMode::Repeat, WrapMode::ClampToEdge, WrapMode::MirroredRepeat})
      for (float u : coordinates)
        for (float v : coordinates) {
          try {
            const Color n = sample_nearest(texture, {u, v}, wrap);
            const Color b = sample_bilinear(texture, {u, v}, wrap);
            const Color t = sample_trilinear(pyramid, {u, v}, 2.5f, wrap);
            non_finite += !finite(n) + !finite(b) + !finite(t);
            // Filtered values stay inside the texels' range.
            for (const Color& c : {n, b, t})
              if (c.r < -1e-5f || c.r > 1 + 1e-5f) ++non_finite;
          } catch (const std::out_of_range&) {
            ++throws;
          }
          samples += 3;
        }
  }
  EXPECT_EQ(throws, 0u) << "texel reads outside the texture, of " << samples << " samples";
  EXPECT_EQ(non_finite, 0u);
}

TEST(TexturingStability, WrapPrecisionNearAMillion) {
  // The float uv 1e6 + 0.3 is 1000000.3125; in double, u W - 1/2 keeps its fraction, so nearest picks
  // texel floor(0.3125 * 16) = 5 of a 16-wide texture.
  Image texture(16, 1);
  for (int i = 0; i < 16; ++i) texture.at(i, 0) = Color(static_cast<float>(i) / 15.0f, 0, 0, 1);
  EXPECT_FLOAT_EQ(sample_nearest(texture, {1e6f + 0.3f, 0.5f}, WrapMode::Repeat).r, 5.0f / 15.0f);
  EXPECT_FLOAT_EQ(sample_nearest(texture, {-1e6f + 0.3f, 0.5f}, WrapMode::Repeat).r, 5.0f / 15.0f);
  EXPECT_EQ(wrap_texel(16e6 + 5, 16, WrapMode::MirroredRepeat), 5);
}

TEST(TexturingStability, DerivativesZeroAndInfiniteClampToThePyramid) {
  for (int levels : {1, 3, 7}) {
    EXPECT_EQ(level_of_detail(0, 0, 0, 0, 64, 64, levels), 0.0f);
    EXPECT_EQ(level_of_detail(kInf, kInf, kInf, kInf, 64, 64, levels), static_cast<float>(levels - 1));
    EXPECT_EQ(level_of_detail(kNan, 0, 0, kNan, 64, 64, levels), 0.0f);
    EXPECT_EQ(level_of_detail(1e30f, 0, 0, 0, 64, 64, levels), static_cast<float>(levels - 1));
  }
  const std::vector<Image> p = build_pyramid(checkerboard({3, 5}, {3, 5}, Color(1), Color(0, 0, 0, 1)));
  ASSERT_EQ(p.size(), 3u);  // 3x5, 1x2, 1x1
  EXPECT_EQ(p[1].width(), 1);
  EXPECT_EQ(p[1].height(), 2);
  for (float lambda : {-kInf, kInf, kNan, 1e9f})
    EXPECT_TRUE(finite(sample_trilinear(p, {0.3f, 0.3f}, lambda, WrapMode::Repeat))) << lambda;
}

TEST(TexturingStability, NanDirectionsAndNormals) {
  std::array<Image, 6> faces;
  for (Image& f : faces) f = Image(2, 2, Color(0.5f, 0.5f, 0.5f, 1));
  for (glm::vec3 d : {glm::vec3(kNan, 0, 0), glm::vec3(0), glm::vec3(kInf, 1, 0), glm::vec3(-kInf, kNan, 1)})
    EXPECT_TRUE(finite(sample_cube(faces, d)));
  const glm::vec3 r = reflect_direction({0, 0, -1}, {0, 0, 0});
  EXPECT_EQ(r, glm::vec3(0, 0, -1));
}

class TexturingStabilityScenes : public ::testing::TestWithParam<const char*> {};

TEST_P(TexturingStabilityScenes, NoNanPixelNoStrayWriteBothVersions) {
  const Scene scene =
      load_scene(resolve_path(std::string("data/scenes/06_texturing/") + GetParam() + ".json"));
  auto module = find_module("06");
  static GlSession gl;
  for (const char* filter : {"nearest", "bilinear", "trilinear"}) {
    ParameterValues params(module->info().parameters);
    params.set("filter", filter);
    RenderOutput cpu;
    ASSERT_NO_THROW(cpu = render_cpu(*module, scene, scene.width, scene.height, params)) << filter;
    EXPECT_EQ(non_finite_pixels(cpu.image), 0u) << filter;
    EXPECT_EQ(cpu.out_of_bounds_writes, 0u) << filter;
    const RenderOutput g = render_gl(*module, scene, scene.width, scene.height, params, gl);
    EXPECT_EQ(non_finite_pixels(g.image), 0u) << filter;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, TexturingStabilityScenes,
                         ::testing::Values("stability_tiny_textures", "stability_huge_uv",
                                           "grazing_checker_plane"));

TEST(TexturingStability, ErrorAgainstTruthInsideTheStatedBound) {
  // The README's bounds on grazing_checker_plane at 1 sample per pixel (mean abs 8-bit error against
  // the 64-sample truth): measured 9.84 nearest, 7.98 bilinear, 5.73 trilinear.
  const Scene scene = load_scene(resolve_path("data/scenes/06_texturing/grazing_checker_plane.json"));
  auto module = find_module("06");
  const ParameterValues defaults(module->info().parameters);
  StageLog truth_log;
  const std::optional<Image> truth =
      find_truth("06")->image(RenderRequest{scene, scene.width, scene.height, defaults, truth_log});
  ASSERT_TRUE(truth.has_value());
  for (const auto& [filter, bound] : std::vector<std::pair<const char*, double>>{
           {"nearest", 11.0}, {"bilinear", 9.0}, {"trilinear", 6.5}}) {
    ParameterValues params(module->info().parameters);
    params.set("filter", filter);
    const RenderOutput out = render_cpu(*module, scene, scene.width, scene.height, params);
    StageLog log;
    const RenderRequest request{scene, scene.width, scene.height, params, log};
    const double error = find_truth("06")->error(request, out.image, *truth).value;
    EXPECT_LE(error, bound) << filter;
    EXPECT_GT(error, 0.5 * bound) << filter << ": suspiciously close to the truth";
  }
}

}  // namespace
}  // namespace gfxlab

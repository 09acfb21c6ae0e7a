// Module 06 unit tests: 06.1-06.6 function by function (the reference's edge cases), the textures
// section's errors, and the ground truth's ordering of the filter modes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "contracts/texturing.h"
#include "core/errors.h"
#include "core/paths.h"
#include "module_api/render.h"
#include "modules/06_texturing/scene.h"
#include "modules/06_texturing/truth.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace texturing;

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

Image numbered(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.at(x, y) = Color(static_cast<float>(x), static_cast<float>(y), 0, 1);
  return image;
}

TEST(TexturingProjections, PlanarIsXyPlusHalf) {
  EXPECT_EQ(planar_uv({0, 0, 5}), glm::vec2(0.5f, 0.5f));
  EXPECT_EQ(planar_uv({0.5f, -0.5f, -3}), glm::vec2(1.0f, 0.0f));
}

TEST(TexturingProjections, CylindricalSeamAndAxis) {
  EXPECT_FLOAT_EQ(cylindrical_uv({1, 0, 0}).x, 0.0f);       // longitude 0 on +x
  EXPECT_NEAR(cylindrical_uv({0, 0, -1}).x, 0.25f, 1e-6f);  // growing towards -z
  EXPECT_NEAR(cylindrical_uv({-1, 0, 0}).x, 0.5f, 1e-6f);
  EXPECT_NEAR(cylindrical_uv({0, 0, 1}).x, 0.75f, 1e-6f);
  const float just_below_seam = cylindrical_uv({1, 0, 1e-4f}).x;  // just past 3/4 turn + ...: close to 1
  EXPECT_GT(just_below_seam, 0.99f);
  EXPECT_LT(just_below_seam, 1.0f);
  EXPECT_EQ(cylindrical_uv({0, 0.25f, 0}), glm::vec2(0.0f, 0.75f));  // the axis
}

TEST(TexturingProjections, SphericalPolesAndOrigin) {
  EXPECT_NEAR(spherical_uv({0, 3, 0}).y, 1.0f, 1e-6f);
  EXPECT_NEAR(spherical_uv({0, -3, 0}).y, 0.0f, 1e-6f);
  EXPECT_FLOAT_EQ(spherical_uv({0, 3, 0}).x, 0.0f);
  EXPECT_EQ(spherical_uv({0, 0, 0}), glm::vec2(0.0f, 0.5f));
  EXPECT_NEAR(spherical_uv({1, 1, 0}).y, 0.75f, 1e-6f);  // latitude 45 degrees
}

TEST(TexturingProjections, AtlasCells) {
  const glm::vec2 a = atlas_uv({0.5f, 0.5f}, 4, 3, 2);  // cell 4: column 1, row 1
  EXPECT_NEAR(a.x, 0.5f, 1e-6f);
  EXPECT_NEAR(a.y, 0.75f, 1e-6f);
  EXPECT_EQ(atlas_uv({2.0f, -1.0f}, 0, 2, 2), glm::vec2(0.5f, 0.0f));           // clamped
  EXPECT_EQ(atlas_uv({0.0f, 0.0f}, 5, 2, 2), atlas_uv({0.0f, 0.0f}, 1, 2, 2));  // wraps
}

TEST(TexturingInterpolation, PerspectiveAgainstScreen) {
  const std::array<glm::vec4, 3> c = {glm::vec4(0), glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0)};
  const glm::dvec3 half(0.5, 0.5, 0.0), inv_w(1.0, 0.25, 1.0);
  const glm::vec4 screen = interpolate_attribute(half, inv_w, c, barycentrics::Interpolation::ScreenSpace);
  const glm::vec4 persp = interpolate_attribute(half, inv_w, c, barycentrics::Interpolation::Perspective);
  EXPECT_FLOAT_EQ(screen.x, 0.5f);
  EXPECT_NEAR(persp.x, 0.2f, 1e-6f);  // (0.5 * 0.25) / (0.5 + 0.125): the far corner counts less
}

TEST(TexturingWrap, GlTable) {
  // size 4, texels -6..9
  const int repeat[] = {2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1};
  const int clamp[] = {0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 3, 3, 3, 3, 3, 3};
  const int mirror[] = {2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
  for (int i = -6; i <= 9; ++i) {
    EXPECT_EQ(wrap_texel(i, 4, WrapMode::Repeat), repeat[i + 6]) << i;
    EXPECT_EQ(wrap_texel(i, 4, WrapMode::ClampToEdge), clamp[i + 6]) << i;
    EXPECT_EQ(wrap_texel(i, 4, WrapMode::MirroredRepeat), mirror[i + 6]) << i;
  }
  EXPECT_EQ(wrap_texel(1e15 + 3, 4, WrapMode::Repeat), 3);
  EXPECT_EQ(wrap_texel(-1e300, 4, WrapMode::ClampToEdge), 0);
  EXPECT_EQ(wrap_texel(kInf, 4, WrapMode::ClampToEdge), 3);
  EXPECT_EQ(wrap_texel(kNan, 4, WrapMode::MirroredRepeat), 0);
}

TEST(TexturingSampling, NearestAndBilinearAtTexelCentres) {
  const Image t = numbered(4, 2);
  EXPECT_EQ(sample_nearest(t, {0.3f, 0.7f}, WrapMode::Repeat), Color(1, 1, 0, 1));
  // At a texel centre bilinear returns that texel; halfway between two it is their mean.
  EXPECT_EQ(sample_bilinear(t, {2.5f / 4, 0.5f / 2}, WrapMode::Repeat), Color(2, 0, 0, 1));
  const Color mid = sample_bilinear(t, {3.0f / 4, 0.25f}, WrapMode::Repeat);
  EXPECT_FLOAT_EQ(mid.r, 2.5f);
  // Repeat wraps the right neighbour of the last texel to texel 0; clamp keeps the last.
  EXPECT_FLOAT_EQ(sample_bilinear(t, {1.0f, 0.25f}, WrapMode::Repeat).r, 1.5f);
  EXPECT_FLOAT_EQ(sample_bilinear(t, {1.0f, 0.25f}, WrapMode::ClampToEdge).r, 3.0f);
  EXPECT_EQ(sample_nearest(t, {kNan, kInf}, WrapMode::Repeat), Color(0, 0, 0, 1));
}

TEST(TexturingPyramid, GlSizesAndTheMeanKept) {
  const Image base = numbered(100, 37);
  const std::vector<Image> p = build_pyramid(base);
  ASSERT_EQ(p.size(), 7u);  // floor(log2(100)) + 1
  const int widths[] = {100, 50, 25, 12, 6, 3, 1}, heights[] = {37, 18, 9, 4, 2, 1, 1};
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p[k].width(), widths[k]) << k;
    EXPECT_EQ(p[k].height(), heights[k]) << k;
  }
  // Every texel of the level above counts equally (2 taps or the 3-tap box), so the mean survives.
  auto mean = [](const Image& image) {
    glm::dvec4 sum(0);
    for (const Color& c : image.pixels()) sum += glm::dvec4(c);
    return sum / static_cast<double>(image.pixels().size());
  };
  for (const Image& level : p) {
    EXPECT_NEAR(mean(level).x, mean(base).x, 1e-3) << level.width() << "x" << level.height();
    EXPECT_NEAR(mean(level).y, mean(base).y, 1e-3) << level.width() << "x" << level.height();
  }
  EXPECT_TRUE(build_pyramid(Image()).empty());
}

TEST(TexturingLevelOfDetail, GlFormulaAndClamps) {
  EXPECT_FLOAT_EQ(level_of_detail(4 / 64.0f, 0, 0, 1 / 64.0f, 64, 64, 7), 2.0f);
  EXPECT_FLOAT_EQ(level_of_detail(0, 0, 0, 0, 64, 64, 7), 0.0f);
  EXPECT_FLOAT_EQ(level_of_detail(kInf, 0, 0, 0, 64, 64, 7), 6.0f);
  EXPECT_FLOAT_EQ(level_of_detail(kNan, 0, 0, 0, 64, 64, 7), 0.0f);
  EXPECT_FLOAT_EQ(level_of_detail(1e-4f, 0, 0, 0, 64, 64, 7), 0.0f);  // magnification
  const std::vector<Image> p = build_pyramid(numbered(8, 8));
  const Color a = sample_trilinear(p, {0.3f, 0.3f}, 1.5f, WrapMode::Repeat);
  const Color lo = sample_bilinear(p[1], {0.3f, 0.3f}, WrapMode::Repeat);
  const Color hi = sample_bilinear(p[2], {0.3f, 0.3f}, WrapMode::Repeat);
  EXPECT_NEAR(a.r, 0.5f * (lo.r + hi.r), 1e-5f);
}

TEST(TexturingEnvironment, ReflectionAndCubeFaces) {
  EXPECT_EQ(reflect_direction({1, -1, 0}, {0, 5, 0}), glm::vec3(1, 1, 0));
  const glm::vec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    const CubeCoordinate c = cube_coordinate(axes[f] * 3.0f);
    EXPECT_EQ(c.face, f);
    EXPECT_FLOAT_EQ(c.s, 0.5f);
    EXPECT_FLOAT_EQ(c.t, 0.5f);
  }
  // +X: s grows towards -z, t towards -y (table 8.19).
  const CubeCoordinate c = cube_coordinate({1, -0.5f, -0.5f});
  EXPECT_FLOAT_EQ(c.s, 0.75f);
  EXPECT_FLOAT_EQ(c.t, 0.75f);
}

TEST(TexturingScene, BadTexturesNameTheirPath) {
  const auto load = [](const std::string& textures, const std::string& material) {
    return parse_scene(
        nlohmann::json::parse(R"({"textures": )" + textures +
                              R"(, "objects": [{"shape": "cube", "material": )" + material + "}]}"),
        "bad.json");
  };
  auto module = find_module("06");
  ParameterValues params(module->info().parameters);
  try {
    scene_textures(load(R"([{"name": "a", "checkerboard": {}, "gradient": {}}])", "{}"));
    FAIL() << "two kinds accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("textures[0]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(render_cpu(*module, load("[]", R"({"texture": "missing"})"), 16, 16, params), InputError);
  try {
    render_cpu(*module, load("[]", R"({"texture": "missing"})"), 16, 16, params);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"missing\""), std::string::npos) << e.what();
  }
}

TEST(TexturingTruth, TrilinearAndSupersamplingBeatNearest) {
  const Scene scene = load_scene(resolve_path("data/scenes/06_texturing/grazing_checker_plane.json"));
  auto module = find_module("06");
  const int w = 128, h = 96;
  auto error = [&](const char* filter, const char* samples) {
    ParameterValues p(module->info().parameters);
    p.set("filter", filter);
    p.set("supersampling", samples);
    const RenderOutput out = render_cpu(*module, scene, w, h, p);
    StageLog log;
    const RenderRequest request{scene, w, h, p, log};
    const std::optional<Image> truth = find_truth("06")->image(request);
    return find_truth("06")->error(request, out.image, *truth).value;
  };
  const double nearest = error("nearest", "1"), trilinear = error("trilinear", "1");
  const double nearest16 = error("nearest", "16");
  EXPECT_LT(trilinear, 0.8 * nearest) << trilinear << " vs " << nearest;
  EXPECT_LT(nearest16, 0.5 * nearest) << nearest16 << " vs " << nearest;
}

}  // namespace
}  // namespace gfxlab

// Module 07: the student's functions against the framework's double-precision references and the
// rules of shadow_maps.h, the CPU version against the ray-cast truth, and the wiring (points,
// parameters, the verbose log of a scene without shadows).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "contracts/shadow_maps.h"
#include "core/paths.h"
#include "module_api/render.h"
#include "modules/07_shadow_maps/pipeline.h"
#include "modules/07_shadow_maps/truth.h"
#include "modules/registry.h"
#include "support/build_paths.h"
#include "support/gfxlab_command.h"

namespace gfxlab {
namespace {

using namespace shadow_maps;

const float kNan = std::numeric_limits<float>::quiet_NaN();

Light sun(glm::vec3 direction) {
  Light l;
  l.type = LightType::Directional;
  l.direction = glm::normalize(direction);
  l.casts_shadows = true;
  return l;
}

Light spot_light() {
  Light l;
  l.type = LightType::Spot;
  l.position = {0.5f, 3, 1};
  l.direction = glm::normalize(glm::vec3(-0.1f, -1, -0.3f));
  l.outer_degrees = 35;
  l.inner_degrees = 25;
  l.shadow_near = 0.3f;
  l.shadow_far = 15;
  l.casts_shadows = true;
  return l;
}

TEST(ShadowMapsLightSpace, ViewProjectionMatchesTheReference) {
  const ShadowBounds bounds{{0.2f, -0.1f, 0.4f}, 3.0f};
  for (const Light& light : {sun({-1, -2, -0.5f}), sun({0, -1, 0}), spot_light()}) {
    const glm::mat4 m = light_view_projection(light, bounds);
    const glm::dmat4 e = reference_light_view_projection(light, bounds);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(m[c][r], e[c][r], 1e-5 + 1e-5 * std::abs(e[c][r])) << c << r;
  }
}

TEST(ShadowMapsLightSpace, DirectionalFrustumHoldsTheWholeBoundingSphere) {
  const ShadowBounds bounds{{1, 2, -1}, 2.5f};
  const Light light = sun({-0.3f, -1, 0.6f});
  const glm::mat4 m = light_view_projection(light, bounds);
  for (const glm::vec3 d : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, -1, 0),
                            glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), light.direction, -light.direction}) {
    const glm::vec4 s = to_light_space(m, bounds.center + 0.999f * bounds.radius * d);
    EXPECT_TRUE(inside_light_frustum(s)) << s.x << " " << s.y << " " << s.z << " " << s.w;
  }
  // The centre lands in the middle of the map at depth 1/2; nearer the light is smaller depth.
  const glm::vec4 c = to_light_space(m, bounds.center);
  EXPECT_NEAR(c.x, 0.5f, 1e-5);
  EXPECT_NEAR(c.y, 0.5f, 1e-5);
  EXPECT_NEAR(c.z, 0.5f, 1e-5);
  EXPECT_LT(to_light_space(m, bounds.center - light.direction).z, c.z);
}

TEST(ShadowMapsDepthPass, MatchesTheRayCastMapAwayFromEdges) {
  const std::vector<glm::vec3> positions = {{-1, 0, -1},        {1, 0, -1},           {1, 0, 1},
                                            {-1, 0, 1},         {-0.4f, 0.5f, -0.4f}, {0.4f, 0.5f, -0.4f},
                                            {0.4f, 0.5f, 0.4f}, {-0.4f, 0.5f, 0.4f}};
  const std::vector<std::uint32_t> indices = {0, 2, 1, 0, 3, 2, 4, 6, 5, 4, 7, 6};
  for (const Light& light : {sun({0.3f, -1, 0.2f}), spot_light()}) {
    const glm::mat4 m(reference_light_view_projection(light, shadow_bounds(positions)));
    const int size = 48;
    const ShadowMap map = render_shadow_map(positions, indices, m, size);
    ASSERT_EQ(map.size, size);
    ASSERT_EQ(map.depth.size(), static_cast<std::size_t>(size * size));
    const ReferenceDepthMap truth = reference_depth_map(positions, indices, glm::dmat4(m), size);
    std::size_t close = 0, covered = 0;
    for (std::size_t i = 0; i < map.depth.size(); ++i) {
      if (std::abs(map.depth[i] - truth.depth[i]) < 1e-5) ++close;
      if (truth.triangle[i] >= 0) ++covered;
    }
    EXPECT_GT(covered, map.depth.size() / 8);
    // Only texels on a silhouette (the table top's edge) may differ.
    EXPECT_GE(close, map.depth.size() * 95 / 100) << close << " of " << map.depth.size();
  }
}

TEST(ShadowMapsLightSpace, TexelsAndTheShadowTest) {
  EXPECT_EQ(shadow_texel({0.3f, 0.71f}, 64), glm::ivec2(19, 45));
  EXPECT_EQ(shadow_texel({1.0f, -0.001f}, 64), glm::ivec2(64, -1));
  EXPECT_EQ(shadow_texel({1e30f, -1e30f}, 64), glm::ivec2(64, -1));
  EXPECT_EQ(shadow_texel({kNan, 0.5f}, 64), glm::ivec2(-1, 32));
  ShadowMap map;
  map.size = 2;
  map.depth = {0.25f, 0.5f, 0.75f, 1.0f};
  EXPECT_TRUE(shadow_test(map, 0, 0, 0.2f, 0));
  EXPECT_FALSE(shadow_test(map, 0, 0, 0.3f, 0));
  EXPECT_TRUE(shadow_test(map, 0, 0, 0.3f, 0.06f));
  EXPECT_TRUE(shadow_test(map, 5, 0, 0.99f, 0));  // the border depth 1
}

TEST(ShadowMapsBias, SlopeScaledGrowsWithTheAngleAndIsClamped) {
  EXPECT_FLOAT_EQ(shadow_bias(BiasMode::None, 0.01f, 0.5f), 0.0f);
  EXPECT_FLOAT_EQ(shadow_bias(BiasMode::NormalOffset, 0.01f, 0.5f), 0.0f);
  EXPECT_FLOAT_EQ(shadow_bias(BiasMode::Constant, 0.01f, 0.1f), 0.01f);
  EXPECT_FLOAT_EQ(shadow_bias(BiasMode::SlopeScaled, 0.01f, 1.0f), 0.01f);  // tan clamped up to 1
  EXPECT_NEAR(shadow_bias(BiasMode::SlopeScaled, 0.01f, 0.5f), 0.01 * std::sqrt(3.0), 1e-7);
  EXPECT_FLOAT_EQ(shadow_bias(BiasMode::SlopeScaled, 0.01f, 1e-4f), 0.01f * kMaxSlopeScale);
  EXPECT_FLOAT_EQ(shadow_bias(BiasMode::SlopeScaled, 0.01f, -0.5f), 0.01f * kMaxSlopeScale);
  EXPECT_FLOAT_EQ(shadow_bias(BiasMode::SlopeScaled, 0.01f, kNan), 0.01f * kMaxSlopeScale);
  const Light light = spot_light();
  const ShadowBounds bounds{{0, 0, 0}, 2};
  EXPECT_FLOAT_EQ(texel_world_size(sun({0, -1, 0}), bounds, {}, 512), 4.0f / 512);
  const glm::vec3 two_along = light.position + 2.0f * light.direction;
  EXPECT_NEAR(texel_world_size(light, bounds, two_along, 256), 2 * 2 * std::tan(glm::radians(35.0)) / 256,
              1e-6);
  const glm::vec3 p = normal_offset_point({1, 2, 3}, {0, 1, 0}, 2, 0.25f);
  EXPECT_FLOAT_EQ(p.y, 2.5f);
}

TEST(ShadowMapsPcf, FractionOfLitTapsWithTheBorderLit) {
  ShadowMap map;
  map.size = 4;
  map.depth.assign(16, 0.8f);
  map.depth[1 * 4 + 1] = 0.2f;  // one blocker texel at (1, 1)
  const glm::vec2 at11(1.5f / 4, 1.5f / 4);
  EXPECT_FLOAT_EQ(pcf_visibility(map, at11, 0.5f, 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(pcf_visibility(map, at11, 0.5f, 0, 1), 8.0f / 9);
  EXPECT_FLOAT_EQ(pcf_visibility(map, at11, 0.5f, 0, 2), 24.0f / 25);
  EXPECT_FLOAT_EQ(pcf_visibility(map, {0.1f, 0.1f}, 0.9f, 0, 1), 5.0f / 9);  // 5 border taps lit
  EXPECT_FLOAT_EQ(pcf_visibility(map, at11, 0.5f, 0, -3), 0.0f);             // radius clamped to 0
}

TEST(ShadowMapsBorder, OutsideTheFrustumIsLitAndNanIsSafe) {
  EXPECT_FLOAT_EQ(stored_depth(ShadowMap{}, 0, 0), 1.0f);
  EXPECT_FALSE(inside_light_frustum({1.01f, 0.5f, 0.5f, 1}));
  EXPECT_FALSE(inside_light_frustum({0.5f, 0.5f, 1.01f, 1}));
  EXPECT_FALSE(inside_light_frustum({0.5f, 0.5f, 0.5f, -1}));
  EXPECT_FALSE(inside_light_frustum({kNan, 0.5f, 0.5f, 1}));
  EXPECT_TRUE(inside_light_frustum({0, 1, 0.5f, 1}));
  ShadowCaster caster;
  caster.light = sun({0, -1, 0});
  caster.bounds = {{0, 0, 0}, 1};
  caster.view_projection = light_view_projection(caster.light, caster.bounds);
  caster.map.size = 8;
  caster.map.depth.assign(64, 0.0f);  // everything in the map occludes
  ShadowSettings settings;
  EXPECT_FLOAT_EQ(shadow_visibility(caster, {0, 0, 0}, {0, 1, 0}, settings), 0.0f);
  EXPECT_FLOAT_EQ(shadow_visibility(caster, {5, 0, 0}, {0, 1, 0}, settings), 1.0f);  // outside: lit
  EXPECT_FLOAT_EQ(shadow_visibility(caster, {kNan, 0, 0}, {0, 1, 0}, settings), 1.0f);
  const float v = shadow_visibility(caster, {0, 0, 0}, {kNan, kNan, kNan}, settings);
  EXPECT_TRUE(v >= 0 && v <= 1);
}

TEST(ShadowMapsWiring, QualityKnobAndSeries) {
  auto module = find_module("07");
  const ModuleInfo& info = module->info();
  EXPECT_EQ(info.quality_knob, "map_size");
  EXPECT_EQ(info.sweep_series, "pcf_radius");
}

/// Wrong pixels of the CPU visibility view against the ray-cast truth.
ShadowErrors cpu_errors(const std::string& scene_name, const std::vector<std::string>& sets) {
  const Scene scene = load_scene(resolve_path("data/scenes/07_shadow_maps/" + scene_name + ".json"));
  auto module = find_module("07");
  ParameterValues params(module->info().parameters);
  params.set("view", "visibility");
  for (const std::string& s : sets) params.set_assignment(s);
  const RenderOutput out = render_cpu(*module, scene, scene.width, scene.height, params);
  const std::optional<Image> truth = shadow_truth_image(scene, scene.width, scene.height);
  EXPECT_TRUE(truth.has_value());
  return truth ? shadow_errors(out.image, *truth, scene.background) : ShadowErrors{};
}

TEST(ShadowMapsCpu, BiasCuresAcneAtAGrazingLight) {
  const ShadowErrors none = cpu_errors("grazing_light", {"bias=none", "pcf_radius=0"});
  const ShadowErrors slope = cpu_errors("grazing_light", {"bias=slope_scaled", "pcf_radius=0"});
  const ShadowErrors offset = cpu_errors("grazing_light", {"bias=normal_offset", "pcf_radius=0"});
  std::printf(
      "[ shadow_maps ] grazing_light acne (wrongly shadowed of %zu): none %zu, slope %zu, offset %zu\n",
      none.counted, none.wrongly_shadowed, slope.wrongly_shadowed, offset.wrongly_shadowed);
  EXPECT_GT(none.counted, 3000u);
  EXPECT_GT(none.wrongly_shadowed, none.counted / 10);  // acne: a tenth of the floor and more
  EXPECT_LT(slope.wrongly_shadowed * 10, none.wrongly_shadowed);
  EXPECT_LT(offset.wrongly_shadowed * 10, none.wrongly_shadowed);
}

TEST(ShadowMapsCpu, DefaultSettingsStayInsideTheStatedBound) {
  for (const char* scene : {"box_sphere_sun", "spot_columns"}) {
    const ShadowErrors e = cpu_errors(scene, {});
    std::printf("[ shadow_maps ] %s default: wrongly lit %zu, wrongly shadowed %zu of %zu\n", scene,
                e.wrongly_lit, e.wrongly_shadowed, e.counted);
    EXPECT_GT(e.counted, 3000u) << scene;
    // The stated bound (README): at most 2% of the counted pixels wrong at map 1024, PCF 1.
    EXPECT_LE((e.wrongly_lit + e.wrongly_shadowed) * 50, e.counted) << scene;
  }
}

TEST(ShadowMapsCli, VerboseShowsWhetherAShadowPassWasSetUp) {
  using testing::contains;
  using testing::show;
  const std::string out = testing::test_tmp() + "/shadow_maps_verbose.png";
  for (const char* backend : {"cpu", "gl"}) {
    const testing::CommandResult none =
        testing::gfxlab({"render", "07", "data/scenes/07_shadow_maps/no_shadows.json", "--backend", backend,
                         "--out", out, "--verbose"});
    ASSERT_EQ(none.exit_code, 0) << show(none);
    EXPECT_TRUE(contains(none.out, "shadow pass: none (no light casts shadows)")) << show(none);
    EXPECT_FALSE(contains(none.out, "1024x1024")) << show(none);  // no map of the default size
    EXPECT_FALSE(contains(none.out, "DEPTH_COMPONENT24")) << show(none);
    const testing::CommandResult some =
        testing::gfxlab({"render", "07", "data/scenes/07_shadow_maps/box_sphere_sun.json", "--backend",
                         backend, "--out", out, "--verbose", "--set", "map_size=512"});
    ASSERT_EQ(some.exit_code, 0) << show(some);
    EXPECT_TRUE(contains(some.out, "shadow map")) << show(some);
    EXPECT_TRUE(contains(some.out, "512x512")) << show(some);
    EXPECT_FALSE(contains(some.out, "shadow pass: none")) << show(some);
  }
}

}  // namespace
}  // namespace gfxlab

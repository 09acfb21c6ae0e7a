// Module 07 stability suite: a light at grazing angles (acne), a light direction parallel to a
// surface, a light inside geometry, extreme near and far planes for the light, a scene whose lights
// cast no shadows, NaN and huge inputs to the student's functions, and bad input (an InputError that
// names the scene file and the JSON path). No crash, no NaN pixel, no write outside the framebuffer.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "contracts/shadow_maps.h"
#include "core/errors.h"
#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/07_shadow_maps/truth.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace shadow_maps;

GlSession& session() {
  static GlSession gl;
  return gl;
}

void expect_finite_in_range(const Image& image, const std::string& what) {
  for (const Color& c : image.pixels())
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(std::isfinite(c[k])) << what;
      ASSERT_GE(c[k], 0.0f) << what;
      ASSERT_LE(c[k], 1.0f) << what;
    }
}

struct Both {
  RenderOutput cpu, gl;
};

Both render(const Scene& scene, const std::vector<std::string>& sets) {
  auto module = find_module("07");
  ParameterValues params(module->info().parameters);
  for (const std::string& s : sets) params.set_assignment(s);
  return {render_cpu(*module, scene, scene.width, scene.height, params),
          render_gl(*module, scene, scene.width, scene.height, params, session())};
}

Scene bundled(const std::string& name) {
  return load_scene(resolve_path("data/scenes/07_shadow_maps/" + name + ".json"));
}

/// The share of pixels darker than half grey in a visibility image.
double shadowed_share(const Image& image) {
  std::size_t n = 0;
  for (const Color& c : image.pixels())
    if (c.r < 0.5f) ++n;
  return static_cast<double>(n) / static_cast<double>(image.pixels().size());
}

class ShadowMapsStabilityScenes : public ::testing::TestWithParam<const char*> {};

TEST_P(ShadowMapsStabilityScenes, NoNanPixelNoStrayWriteBothVersions) {
  const Scene scene = bundled(GetParam());
  struct Run {
    const char* view;
    const char* bias;
    const char* size;
  };
  std::vector<Run> runs = {{"shaded", "slope_scaled", "4096"}};  // the largest map once
  for (const char* view : {"shaded", "visibility"})
    for (const char* bias : {"none", "constant", "slope_scaled", "normal_offset"})
      runs.push_back({view, bias, "256"});
  for (const Run& r : runs) {
    const std::string what = std::string(GetParam()) + " " + r.view + " " + r.bias + " " + r.size;
    const Both out = render(scene, {std::string("view=") + r.view, std::string("bias=") + r.bias,
                                    std::string("map_size=") + r.size, "pcf_radius=1"});
    expect_finite_in_range(out.cpu.image, what + " cpu");
    expect_finite_in_range(out.gl.image, what + " gl");
    EXPECT_EQ(out.cpu.out_of_bounds_writes, 0u) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(ShadowMapsStability, ShadowMapsStabilityScenes,
                         ::testing::Values("grazing_light", "parallel_light", "light_inside_box",
                                           "extreme_near_far", "no_shadows"));

TEST(ShadowMapsStability, LightInsideGeometryShadowsEverythingOutside) {
  // The spot sits inside a closed box: every point outside the box is behind one of its walls.
  const Scene scene = bundled("light_inside_box");
  const Both out = render(scene, {"view=visibility", "pcf_radius=0"});
  const std::optional<Image> truth = shadow_truth_image(scene, scene.width, scene.height);
  ASSERT_TRUE(truth.has_value());
  const ShadowErrors cpu = shadow_errors(out.cpu.image, *truth, scene.background);
  const ShadowErrors gl = shadow_errors(out.gl.image, *truth, scene.background);
  std::printf("[ shadow_maps ] light inside a box: wrongly lit cpu %zu gl %zu of %zu\n", cpu.wrongly_lit,
              gl.wrongly_lit, cpu.counted);
  EXPECT_GT(shadowed_share(out.cpu.image), 0.3);
  EXPECT_LE(cpu.wrongly_lit * 50, cpu.counted);
  EXPECT_LE(gl.wrongly_lit * 50, gl.counted);
}

TEST(ShadowMapsStability, ParallelLightLeavesTheFloorUnlitAndFinite) {
  // N.L = 0 on the floor: the slope-scaled bias takes its clamp, the floor gets no direct light.
  const Scene scene = bundled("parallel_light");
  const Both out = render(scene, {"view=shaded"});
  const Color floor = out.cpu.image.at(scene.width / 2, 4);  // the bottom row shows the floor
  EXPECT_LT(floor.r, 0.3f);
  expect_finite_in_range(out.gl.image, "parallel gl");
}

TEST(ShadowMapsStability, ExtremeNearFarKeepsAStatedBound) {
  // Near 1e-4, far 1e5: the floor's depths differ from the columns' only in the last bits of the
  // 24-bit map. State what happens: finite, and the wrong share stays below 10% with slope bias
  // (measured 5.5%).
  const Scene scene = bundled("extreme_near_far");
  const Both out = render(scene, {"view=visibility"});
  const std::optional<Image> truth = shadow_truth_image(scene, scene.width, scene.height);
  ASSERT_TRUE(truth.has_value());
  const ShadowErrors e = shadow_errors(out.cpu.image, *truth, scene.background);
  std::printf("[ shadow_maps ] extreme near/far: wrongly lit %zu, wrongly shadowed %zu of %zu\n",
              e.wrongly_lit, e.wrongly_shadowed, e.counted);
  EXPECT_GT(e.counted, 1000u);
  EXPECT_LE((e.wrongly_lit + e.wrongly_shadowed) * 10, e.counted);
}

TEST(ShadowMapsStability, NoShadowCastingLightSetsUpNoShadowPass) {
  const Scene scene = bundled("no_shadows");
  EXPECT_FALSE(scene.needs().shadows);
  const Both out = render(scene, {});
  EXPECT_TRUE(out.cpu.log.mentions("shadow pass: none (no light casts shadows)"));
  EXPECT_TRUE(out.gl.log.mentions("shadow pass: none (no light casts shadows)"));
  EXPECT_FALSE(out.cpu.log.mentions("cpu shadow map"));
  EXPECT_FALSE(out.gl.log.mentions("gl shadow map"));
  auto module = find_module("07");
  ParameterValues params(module->info().parameters);
  params.set("view", "visibility");
  StageLog log;
  EXPECT_FALSE(
      find_truth("07")->image(RenderRequest{scene, scene.width, scene.height, params, log}).has_value());
}

TEST(ShadowMapsStability, NanAndHugeInputsGiveAVisibilityInZeroOne) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  ShadowCaster caster;
  caster.light.type = LightType::Spot;
  caster.light.position = {0, 2, 0};
  caster.light.direction = {0, -1, 0};
  caster.bounds = {{0, 0, 0}, 2};
  caster.view_projection = light_view_projection(caster.light, caster.bounds);
  caster.map.size = 16;
  caster.map.depth.assign(256, 0.5f);
  for (BiasMode mode : {BiasMode::None, BiasMode::Constant, BiasMode::SlopeScaled, BiasMode::NormalOffset}) {
    ShadowSettings s;
    s.bias = mode;
    s.pcf_radius = 3;
    for (const glm::vec3 p : {glm::vec3(nan, 0, 0), glm::vec3(inf, 0, 0), glm::vec3(1e30f, -1e30f, 0),
                              glm::vec3(0, 2, 0), glm::vec3(0, 1e-30f, 0)})
      for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0), glm::vec3(nan), glm::vec3(inf, 0, 0)}) {
        const float v = shadow_visibility(caster, p, n, s);
        EXPECT_TRUE(v >= 0.0f && v <= 1.0f) << p.x << " " << p.y << " " << n.x << " -> " << v;
      }
  }
  EXPECT_FLOAT_EQ(shadow_visibility(caster, {nan, 0, 0}, {0, 1, 0}, ShadowSettings{}), 1.0f);
}

Scene inline_scene(const std::string& lights) {
  return parse_scene(nlohmann::json::parse(R"({"size": [32, 32], "background": [0, 0, 0],
      "camera": {"eye": [0, 3, 3], "target": [0, 0, 0], "near": 0.5, "far": 10},
      "lights": )" + lights + R"(, "objects": [{"shape": "plane", "size": 2}]})"),
                     "bad_shadows.json");
}

void expect_input_error(const std::string& lights, const std::string& path, const std::string& what) {
  try {
    const Scene scene = inline_scene(lights);
    render(scene, {});
    ADD_FAILURE() << "no InputError for " << lights;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("bad_shadows.json"), std::string::npos) << message;
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(ShadowMapsStability, BadShadowInputNamesTheSceneAndThePath) {
  expect_input_error(R"([{"type": "spot", "casts_shadows": true, "shadow_near": 0}])",
                     "lights[0].shadow_near", "shadow_near");
  expect_input_error(R"([{"type": "spot", "casts_shadows": true, "shadow_near": 2, "shadow_far": 1}])",
                     "lights[0]", "shadow_far");
  expect_input_error(R"([{"type": "directional", "casts_shadows": true, "shadow_far": 5}])",
                     "lights[0].shadow_far", "only spot lights");
  expect_input_error(R"([{"type": "point", "casts_shadows": true}])", "lights[0].casts_shadows",
                     "only directional and spot");
  expect_input_error(
      R"([{"type": "directional", "casts_shadows": true}, {"type": "directional", "casts_shadows": true},
                         {"type": "spot", "casts_shadows": true}])",
      "lights", "at most 2");
}

}  // namespace
}  // namespace gfxlab

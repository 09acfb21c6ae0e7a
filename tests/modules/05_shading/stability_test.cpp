// Module 05 stability suite: zero-length and NaN normals, a mesh without normals, a singular model matrix, a
// point light on the surface (d -> 0), lights behind the surface, shininess 0, 1 and 1e4, lights bright
// enough to overflow, back faces, too many lights. No crash, no NaN pixel, no write outside, the stated rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "contracts/shading.h"
#include "core/errors.h"
#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/05_shading/truth.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace shading;

GlSession& session() {
  static GlSession gl;
  return gl;
}

Scene inline_scene(const std::string& lights, const std::string& objects) {
  return parse_scene(nlohmann::json::parse(R"({"size": [48, 48], "background": [0, 0, 0],
      "camera": {"eye": [0, 3, 0.01], "target": [0, 0, 0], "up": [0, 0, -1], "fov_y_degrees": 50, "near": 0.5, "far": 10},
      "lights": )" + lights + R"(, "objects": )" +
                                           objects + "}"),
                     "stability.json");
}

struct Both {
  RenderOutput cpu, gl;
};

Both render(const Scene& scene, const std::string& mode) {
  auto module = find_module("05");
  ParameterValues params(module->info().parameters);
  params.set("shading", mode);
  return {render_cpu(*module, scene, scene.width, scene.height, params),
          render_gl(*module, scene, scene.width, scene.height, params, session())};
}

void expect_finite_in_range(const Image& image, const std::string& what) {
  for (const Color& c : image.pixels())
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(std::isfinite(c[k])) << what;
      ASSERT_GE(c[k], 0.0f) << what;
      ASSERT_LE(c[k], 1.0f) << what;
    }
}

/// The number of pixels not black.
std::size_t lit(const Image& image) {
  std::size_t n = 0;
  for (const Color& c : image.pixels())
    if (quantize_channel(c.r) + quantize_channel(c.g) + quantize_channel(c.b) > 0) ++n;
  return n;
}

/// The brightest 8-bit channel.
int brightest(const Image& image) {
  int b = 0;
  for (const Color& c : image.pixels())
    for (int k = 0; k < 3; ++k) b = std::max(b, int{quantize_channel(c[k])});
  return b;
}

TEST(ShadingStability, BundledStabilityScenesHaveNoNanInAnyMode) {
  for (const char* name : {"stability_shininess", "stability_lights"}) {
    const Scene scene = load_scene(resolve_path(std::string("data/scenes/05_shading/") + name + ".json"));
    for (const char* mode : {"flat", "gouraud", "phong"}) {
      const Both out = render(scene, mode);
      expect_finite_in_range(out.cpu.image, std::string(name) + " cpu " + mode);
      expect_finite_in_range(out.gl.image, std::string(name) + " gl " + mode);
      EXPECT_EQ(out.cpu.out_of_bounds_writes, 0u);
      EXPECT_GT(lit(out.cpu.image), 1000u) << name << " " << mode;
      EXPECT_GE(brightest(out.cpu.image), 250) << name << " " << mode << ": no saturated highlight (cpu)";
      EXPECT_GE(brightest(out.gl.image), 250) << name << " " << mode << ": no saturated highlight (gl)";
    }
  }
}

TEST(ShadingStability, OverflowingLightClampsToWhite) {
  const Scene scene = inline_scene(R"([{"type": "directional", "direction": [0, -1, 0], "intensity": 3e38}])",
                                   R"([{"shape": "plane", "size": 2, "color": [0.5, 0.2, 0.1]}])");
  for (const char* mode : {"flat", "gouraud", "phong"}) {
    const Both out = render(scene, mode);
    const Color centre = out.cpu.image.at(24, 24), gl_centre = out.gl.image.at(24, 24);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(centre[k], 1.0f) << mode;
      EXPECT_EQ(gl_centre[k], 1.0f) << mode;
    }
  }
}

TEST(ShadingStability, BackFacesAreCulled) {
  // A plane turned upside down, seen from above: nothing is drawn, in both versions.
  const Scene scene =
      inline_scene(R"([{"type": "ambient", "intensity": 1}])",
                   R"([{"shape": "plane", "size": 2, "color": [1, 0, 1], "rotate_degrees": [180, 0, 0]}])");
  const Both out = render(scene, "phong");
  EXPECT_EQ(lit(out.cpu.image), 0u);
  EXPECT_EQ(lit(out.gl.image), 0u);
  const Scene upright = inline_scene(R"([{"type": "ambient", "intensity": 1}])",
                                     R"([{"shape": "plane", "size": 2, "color": [1, 0, 1]}])");
  EXPECT_GT(lit(render(upright, "phong").cpu.image), 500u);  // the test can fail: the front face is drawn
}

TEST(ShadingStability, ASingularModelIsAmbientOnlyAndAMeshWithoutNormalsIsLit) {
  // A plane scaled by 0 in y has a singular model matrix: its normals are zero, so ambient only.
  // Inline triangles have no normals: they are computed at load (scene/normals.h) and lit as the
  // face normal lights them, in every mode: 0.5 ka + kd = (1.2 -> 1, 0.6, 0.3).
  const std::string lights =
      R"([{"type": "ambient", "intensity": 0.5}, {"type": "directional", "direction": [0, -1, 0], "intensity": 1}])";
  const Scene no_normals = inline_scene(
      lights,
      R"([{"shape": "triangles", "positions": [[-1, 0, -1], [-1, 0, 1], [1, 0, 1]], "color": [0.8, 0.4, 0.2]}])");
  const Scene singular = inline_scene(
      lights, R"([{"shape": "plane", "size": 2, "color": [0.8, 0.4, 0.2], "scale": [1, 0, 1]}])");
  for (const char* mode : {"flat", "gouraud", "phong"}) {
    std::size_t ambient_only = 0, lit_by_the_light = 0;
    for (const Scene* scene : {&no_normals, &singular}) {
      const Both out = render(*scene, mode);
      for (const Image* image : {&out.cpu.image, &out.gl.image})
        for (const Color& c : image->pixels()) {
          ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
          if (scene == &singular && quantize_channel(c.r) == quantize_channel(0.4f) &&
              quantize_channel(c.g) == quantize_channel(0.2f))
            ++ambient_only;
          if (scene == &no_normals && quantize_channel(c.r) == 255 &&
              quantize_channel(c.g) == quantize_channel(0.6f))
            ++lit_by_the_light;
        }
    }
    if (std::string(mode) != "flat") {
      EXPECT_GT(ambient_only, 500u) << mode;
    }
    EXPECT_GT(lit_by_the_light, 1000u) << mode << ": both versions, lit";
  }
}

TEST(ShadingStability, PointLightOnTheSurfaceAndLightsBehind) {
  SurfacePoint p;
  p.normal = {0, 1, 0};
  p.kd = p.ka = p.ks = {0.5f, 0.5f, 0.5f};
  Light on;
  on.type = LightType::Point;
  on.intensity = 1e6f;
  Light behind = on;
  behind.position = {0, -1, 0};
  for (SpecularModel m : {SpecularModel::Phong, SpecularModel::BlinnPhong})
    for (float s : {0.0f, 1.0f, 1e4f}) {
      p.shininess = s;
      const glm::vec3 c = shade_point(p, {0, 2, 0}, {on, behind}, m);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(c[k], 0.0f) << "d = 0 and N.L < 0 add nothing, s = " << s;
      const LightArrival a = light_arriving(on, {0, 1e-20f, 0});
      EXPECT_TRUE(std::isfinite(a.radiance.x));
    }
}

TEST(ShadingStability, NanNormalsNeverGiveNan) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  Light sun;
  sun.type = LightType::Directional;
  sun.direction = {0, -1, 0};
  Light sky;
  sky.type = LightType::Ambient;
  sky.intensity = 0.25f;
  SurfacePoint p;
  p.kd = p.ka = p.ks = {1, 1, 1};
  for (glm::vec3 n : {glm::vec3(nan, 0, 0), glm::vec3(inf, 1, 0), glm::vec3(0), glm::vec3(1e-30f, 0, 0)}) {
    p.normal = n;
    const glm::vec3 c = shade_point(p, {0, 2, 0}, {sun, sky}, SpecularModel::BlinnPhong);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(c[k], 0.25f);
  }
}

TEST(ShadingStability, TooManyLightsIsAnErrorNamingTheScene) {
  std::string lights = "[";
  for (int i = 0; i < kMaxLights + 1; ++i)
    lights += std::string(i ? "," : "") + R"({"type": "ambient", "intensity": 0.1})";
  const Scene scene = inline_scene(lights + "]", R"([{"shape": "plane", "size": 2}])");
  auto module = find_module("05");
  ParameterValues params(module->info().parameters);
  try {
    render_cpu(*module, scene, 16, 16, params);
    FAIL() << "no error for 9 lights";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stability.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at most 8"), std::string::npos) << e.what();
  }
}

TEST(ShadingStability, PhongShadingStaysWithinTheStatedBoundOfTheExactSphere) {
  // README: Phong shading of the 64-slice sphere is within 1 8-bit step (mean over covered pixels) of
  // the exact sphere, both versions.
  const Scene scene = load_scene(resolve_path("data/scenes/05_shading/sphere_point.json"));
  auto module = find_module("05");
  ParameterValues params(module->info().parameters);
  params.set("tessellation", "64");
  StageLog log;
  const RenderRequest request{scene, scene.width, scene.height, params, log};
  const std::optional<Image> truth = find_truth("05")->image(request);
  ASSERT_TRUE(truth);
  const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
  const RenderOutput gl = render_gl(*module, scene, scene.width, scene.height, params, session());
  EXPECT_LT(find_truth("05")->error(request, cpu.image, *truth).value, 1.0);
  EXPECT_LT(find_truth("05")->error(request, gl.image, *truth).value, 1.0);
}

}  // namespace
}  // namespace gfxlab

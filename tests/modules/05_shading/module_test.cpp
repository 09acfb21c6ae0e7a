// Module 05 unit tests: 05.1-05.5 function by function against the framework's double-precision
// reference, the normal matrix under non-uniform scale, the wiring (points, parameters, scenes),
// the CPU modes on the bundled scenes, and the exact-sphere ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "contracts/shading.h"
#include "core/paths.h"
#include "module_api/render.h"
#include "modules/05_shading/pipeline.h"
#include "modules/05_shading/truth.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace shading;

Light light(LightType type, float intensity, glm::vec3 position = {0, 0, 0},
            glm::vec3 direction = {0, -1, 0}) {
  Light l;
  l.type = type;
  l.intensity = intensity;
  l.position = position;
  l.direction = glm::normalize(direction);
  return l;
}

void expect_near3(glm::vec3 actual, glm::dvec3 expected, double tolerance, const std::string& what) {
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(actual[k], expected[k], tolerance + 1e-4 * std::abs(expected[k])) << what << " channel " << k;
}

TEST(ShadingReflection, DiffuseIsLambert) {
  const glm::vec3 n(0, 1, 0), l = glm::normalize(glm::vec3(1, 1, 0));
  expect_near3(diffuse({0.5f, 0.25f, 1}, n, l, {2, 2, 2}), glm::dvec3(0.5, 0.25, 1) * (2.0 / std::sqrt(2.0)),
               1e-6, "45 degrees");
  expect_near3(diffuse({1, 1, 1}, n, glm::normalize(glm::vec3(1, -1, 0)), {9, 9, 9}), glm::dvec3(0), 0,
               "behind");
  expect_near3(diffuse({1, 1, 1}, glm::vec3(0), l, {1, 1, 1}), glm::dvec3(0), 0, "zero normal");
}

TEST(ShadingReflection, PhongSpecularPeaksInTheMirrorDirection) {
  const glm::vec3 n(0, 1, 0), l = glm::normalize(glm::vec3(1, 1, 0)),
                              mirror = glm::normalize(glm::vec3(-1, 1, 0));
  expect_near3(phong_specular({1, 1, 1}, 50, n, l, mirror, {1, 1, 1}), glm::dvec3(1), 1e-5, "mirror");
  const glm::vec3 off = glm::normalize(glm::vec3(-1, 1.2f, 0));
  expect_near3(phong_specular({1, 1, 1}, 50, n, l, off, {1, 1, 1}),
               reference_phong_specular(glm::dvec3(1), 50, glm::dvec3(n), glm::dvec3(l), glm::dvec3(off),
                                        glm::dvec3(1)),
               1e-6, "off the mirror");
  EXPECT_LT(phong_specular({1, 1, 1}, 50, n, l, off, {1, 1, 1}).x, 0.9f);
  expect_near3(phong_specular({1, 1, 1}, 8, n, glm::normalize(glm::vec3(1, -1, 0)), mirror, {1, 1, 1}),
               glm::dvec3(0), 0, "light behind");
}

TEST(ShadingReflection, ShininessZeroOneAndHuge) {
  const glm::vec3 n(0, 1, 0), l = glm::normalize(glm::vec3(1, 1, 0)),
                              away = glm::normalize(glm::vec3(1, 0.01f, 0));
  // R.V < 0: x = 0, and 0^0 = 1.
  expect_near3(phong_specular({0.5f, 0.5f, 0.5f}, 0, n, l, away, {1, 1, 1}), glm::dvec3(0.5), 1e-6,
               "Phong s = 0");
  expect_near3(blinn_phong_specular({0.5f, 0.5f, 0.5f}, 0, n, l, -l, {1, 1, 1}), glm::dvec3(0.5), 1e-6,
               "Blinn s = 0, H = 0");
  const glm::vec3 v = glm::normalize(glm::vec3(-1, 1.5f, 0));
  for (float s : {1.0f, 1e4f}) {
    const glm::vec3 p = phong_specular({1, 1, 1}, s, n, l, v, {1, 1, 1});
    const glm::vec3 b = blinn_phong_specular({1, 1, 1}, s, n, l, v, {1, 1, 1});
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(b.x)) << s;
    expect_near3(b,
                 reference_blinn_phong_specular(glm::dvec3(1), s, glm::dvec3(n), glm::dvec3(l), glm::dvec3(v),
                                                glm::dvec3(1)),
                 1e-6, "Blinn s");
  }
}

TEST(ShadingReflection, BlinnPhongUsesTheHalfVector) {
  const glm::vec3 n = glm::normalize(glm::vec3(0.2f, 1, 0)), l = glm::normalize(glm::vec3(1, 1, 0)),
                  v = glm::normalize(glm::vec3(-1, 2, 0.3f));
  const glm::vec3 h = glm::normalize(l + v);
  const float expected = std::pow(glm::dot(n, h), 20.0f);
  EXPECT_NEAR(blinn_phong_specular({1, 1, 1}, 20, n, l, v, {1, 1, 1}).y, expected, 1e-5);
}

TEST(ShadingLights, PointFallsOffAsInverseSquareAndClampsNearZero) {
  const Light p = light(LightType::Point, 8, {0, 2, 0});
  LightArrival a = light_arriving(p, {0, 0, 0});
  expect_near3(a.to_light, glm::dvec3(0, 1, 0), 1e-6, "to_light");
  expect_near3(a.radiance, glm::dvec3(2), 1e-6, "8 / 2^2");
  a = light_arriving(p, {0, 2, 0});  // on the light
  expect_near3(a.to_light, glm::dvec3(0), 0, "d = 0");
  expect_near3(a.radiance, glm::dvec3(8 / 1e-4), 1, "d^2 clamped");
  const Light huge = light(LightType::Point, 3e38f, {0, 1e-3f, 0});
  a = light_arriving(huge, {0, 0, 0});
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.radiance[k], kMaxRadiance);
}

TEST(ShadingLights, SpotConeIsSmoothBetweenInnerAndOuter) {
  Light s = light(LightType::Spot, 1, {0, 1, 0});
  s.inner_degrees = 10;
  s.outer_degrees = 40;
  const float axis = light_arriving(s, {0, 0, 0}).radiance.x;
  EXPECT_NEAR(axis, 1.0f, 1e-6);
  float previous = axis;
  for (float x = 0.1f; x < 1.2f; x += 0.1f) {  // leaving the axis: never brighter
    const float r = light_arriving(s, {x, 0, 0}).radiance.x;
    EXPECT_LE(r, previous + 1e-7f) << x;
    previous = r;
  }
  EXPECT_EQ(light_arriving(s, {1.0f, 0, 0}).radiance.x, 0.0f);  // 45 degrees: outside
  const double mid = reference_light_arriving(s, glm::dvec3(0.5, 0, 0)).radiance.x;
  EXPECT_GT(mid, 0.0);
  EXPECT_LT(mid, 1.0 / 1.25);
  EXPECT_NEAR(light_arriving(s, {0.5f, 0, 0}).radiance.x, mid, 1e-5);
  s.inner_degrees = s.outer_degrees = 30;  // hard edge
  EXPECT_GT(light_arriving(s, {0.5f, 0, 0}).radiance.x, 0.0f);
  EXPECT_EQ(light_arriving(s, {0.7f, 0, 0}).radiance.x, 0.0f);
}

TEST(ShadingModel, ShadePointSumsAndClamps) {
  SurfacePoint p;
  p.position = {0, 0, 0};
  p.normal = {0, 2, 0};
  p.kd = {0.5f, 0.5f, 0.5f};
  p.ka = {0.2f, 0.4f, 0.6f};
  p.ks = {0.25f, 0.25f, 0.25f};
  p.shininess = 10;
  const std::vector<Light> lights = {light(LightType::Ambient, 0.5f),
                                     light(LightType::Directional, 1, {}, {0, -1, 0})};
  // ka * 0.5 + kd * 1 + ks * (R.V)^10 with R = V = up.
  expect_near3(shade_point(p, {0, 5, 0}, lights, SpecularModel::Phong),
               glm::dvec3(0.1 + 0.5 + 0.25, 0.2 + 0.75, 1.0 /* 1.05 clamped */), 1e-6, "sum");
  const std::vector<Light> blinding = {light(LightType::Directional, 3e38f, {}, {0, -1, 0})};
  expect_near3(shade_point(p, {0, 5, 0}, blinding, SpecularModel::BlinnPhong), glm::dvec3(1), 0, "clamped");
  p.normal = {std::numeric_limits<float>::quiet_NaN(), 0, 0};
  expect_near3(shade_point(p, {0, 5, 0}, lights, SpecularModel::Phong), glm::dvec3(0.1, 0.2, 0.3), 1e-6,
               "NaN normal");
}

TEST(ShadingNormals, NormalMatrixIsTheInverseTransposeUnderNonUniformScale) {
  const glm::mat4 model = glm::rotate(glm::scale(glm::mat4(1.0f), {3, 0.5f, 1}), 0.4f, {0, 0, 1});
  const glm::mat3 n = normal_matrix(model);
  const glm::dmat3 expected = reference_normal_matrix(glm::dmat4(model));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(n[c][r], expected[c][r], 1e-5) << c << "," << r;
  // A tangent of a surface maps by the model; its normal by the normal matrix; they stay perpendicular.
  const glm::vec3 tangent = glm::normalize(glm::vec3(1, 1, 0)),
                  normal = glm::normalize(glm::vec3(-1, 1, 0.5f));
  EXPECT_NEAR(glm::dot(glm::mat3(model) * tangent, n * normal), 0.0f, 1e-5);
  const glm::mat3 singular = normal_matrix(glm::scale(glm::mat4(1.0f), {1, 0, 1}));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_EQ(singular[c][r], 0.0f);
}

TEST(ShadingNormals, FaceNormalIsCounterClockwiseAndZeroWhenDegenerate) {
  expect_near3(face_normal({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), glm::dvec3(0, 0, 1), 1e-7, "CCW");
  expect_near3(face_normal({0, 0, 0}, {0, 2, 0}, {2, 0, 0}), glm::dvec3(0, 0, -1), 1e-7, "CW");
  expect_near3(face_normal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), glm::dvec3(0), 0, "collinear");
}

TEST(ShadingWiring, QualityKnobAndSeries) {
  auto module = find_module("05");
  const ModuleInfo& info = module->info();
  EXPECT_EQ(info.quality_knob, "shading");
  EXPECT_EQ(info.sweep_series, "tessellation");
}

/// The CPU version's image of a bundled scene.
Image cpu_image(const std::string& scene_name, const std::string& mode,
                const std::string& tessellation = "scene") {
  const Scene scene = load_scene(resolve_path("data/scenes/05_shading/" + scene_name + ".json"));
  auto module = find_module("05");
  ParameterValues params(module->info().parameters);
  params.set("shading", mode);
  params.set("tessellation", tessellation);
  return render_cpu(*module, scene, scene.width, scene.height, params).image;
}

TEST(ShadingCpu, ModesAgreeWithTheExactSphereInOrder) {
  // Finer shading and finer tessellation come closer to the exact sphere.
  const Scene scene = load_scene(resolve_path("data/scenes/05_shading/sphere_point.json"));
  auto module = find_module("05");
  ParameterValues params(module->info().parameters);
  StageLog log;
  const RenderRequest request{scene, scene.width, scene.height, params, log};
  const std::optional<Image> truth = find_truth("05")->image(request);
  ASSERT_TRUE(truth.has_value());
  auto error = [&](const std::string& mode, const std::string& t) {
    return find_truth("05")->error(request, cpu_image("sphere_point", mode, t), *truth).value;
  };
  const double flat = error("flat", "scene"), gouraud = error("gouraud", "scene"),
               phong = error("phong", "scene");
  EXPECT_GT(flat, gouraud);
  EXPECT_GT(gouraud, phong);
  EXPECT_LT(phong, 3.0);
  EXPECT_LT(error("phong", "64"), phong);
  EXPECT_GT(error("flat", "8"), flat);
}

TEST(ShadingCpu, NoNanAndBackFacesCulled) {
  for (const char* scene : {"lights_all_types", "non_uniform_scale", "torus_specular"})
    for (const char* mode : {"flat", "gouraud", "phong"}) {
      const Image image = cpu_image(scene, mode);
      std::size_t lit = 0;
      for (const Color& c : image.pixels()) {
        ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) << scene << " " << mode;
        if (c.r > 0.3f || c.g > 0.3f || c.b > 0.3f) ++lit;
      }
      EXPECT_GT(lit, 200u) << scene << " " << mode;
    }
}

}  // namespace
}  // namespace gfxlab

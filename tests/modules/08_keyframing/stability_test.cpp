// Module 08 stability suite: antipodal quaternions (q and -q), nearly identical quaternions
// (dot = 1 - 1e-9), a single key, t = +-1e9 and NaN, very uneven key spacing (Catmull-Rom's overshoot
// measured, centripetal bounded), zero scale (singular normal matrix). No crash, no NaN, the stated rule.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "contracts/keyframing.h"
#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/08_keyframing/pipeline.h"
#include "modules/08_keyframing/truth.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace keyframing;

const std::string kDir = "data/scenes/08_keyframing/";

GlSession& session() {
  static GlSession gl;
  return gl;
}

bool finite(glm::vec4 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

glm::vec4 about_z(float degrees) {
  const double h = static_cast<double>(degrees) * 3.14159265358979323846 / 360;
  return glm::vec4(glm::dvec4(0, 0, std::sin(h), std::cos(h)));
}

void expect_finite_pixels(const Image& image, const std::string& what) {
  for (const Color& c : image.pixels())
    for (int k = 0; k < 4; ++k) ASSERT_TRUE(std::isfinite(c[k])) << what;
}

TEST(KeyframingStability, AntipodalQuaternionsAreOneRotationAndSlerpStaysPut) {
  const glm::vec4 q = about_z(50);
  for (float u : {0.0f, 0.3f, 0.5f, 1.0f}) {
    const glm::vec4 r = slerp(q, -q, u);
    ASSERT_TRUE(finite(r));
    EXPECT_NEAR(std::abs(glm::dot(r, q)), 1.0f, 1e-6f) << "u = " << u << ": q to -q must not turn";
  }
}

TEST(KeyframingStability, NearlyIdenticalQuaternionsTakeTheNlerpFallback) {
  const glm::dvec4 a(0.2, 0.4, 0.1, 0.8888194417315588);
  const glm::dvec4 b = glm::normalize(a + glm::dvec4(0, 0, 4.5e-5, 0));
  ASSERT_NEAR(glm::dot(glm::normalize(a), b), 1 - 1e-9, 1e-9);
  for (float u : {0.0f, 1e-3f, 0.5f, 1.0f}) {
    const glm::vec4 r = slerp(glm::vec4(glm::normalize(a)), glm::vec4(b), u);
    ASSERT_TRUE(finite(r)) << u;
    EXPECT_NEAR(glm::length(r), 1.0f, 1e-6f);
  }
}

TEST(KeyframingStability, ASingleKeyHoldsAtEveryTime) {
  Track track;
  track.path = Path::Rotation;
  track.interpolation = Interpolation::CatmullRom;
  track.times = {1.0f};
  track.values = {about_z(60)};
  for (float t : {-1e9f, 0.0f, 1.0f, 5.0f, 1e9f, std::numeric_limits<float>::quiet_NaN()})
    for (Interpolation m : {Interpolation::Step, Interpolation::Linear, Interpolation::CatmullRom,
                            Interpolation::Centripetal, Interpolation::CubicSpline}) {
      const glm::vec4 v = sample_track(track, t, m);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(v[k], track.values[0][k], 1e-6f) << "t = " << t;
    }
}

TEST(KeyframingStability, HugeAndNanTimesClampOnEveryBundledScene) {
  const auto module = find_module("08");
  for (const std::string& path : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(path));
    const PreparedAnimation prepared = prepare_animation(scene, 4);
    for (float t : {-1e9f, 1e9f, std::numeric_limits<float>::quiet_NaN()}) {
      const Pose pose = evaluate_pose(prepared.animation.animation, t);
      const Pose end = evaluate_pose(prepared.animation.animation,
                                     t > 0 ? 1e6f : -1e6f);  // already clamped (NaN: before the first key)
      for (std::size_t n = 0; n < pose.nodes.size(); ++n)
        for (int c = 0; c < 4; ++c) {
          ASSERT_TRUE(finite(pose.nodes[n].world[c])) << path << " t = " << t;
          if (!std::isnan(t)) {
            const glm::vec4 d = pose.nodes[n].world[c] - end.nodes[n].world[c];
            EXPECT_LE(glm::length(d), 1e-6f) << path << " t = " << t;
          }
        }
      Framebuffer fb(48, 48, true, scene.background);
      StageLog log;
      draw_pose_cpu(prepared, pose, fb, log);
      expect_finite_pixels(fb.color, path);
    }
  }
}

/// How far a path leaves its keys' bounding box (world units).
double overshoot(const Track& track, Interpolation method) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (glm::vec4 v : track.values) lo = glm::min(lo, glm::vec3(v)), hi = glm::max(hi, glm::vec3(v));
  double worst = 0;
  for (int i = 0; i <= 4000; ++i) {
    const glm::vec3 p(sample_track(track, track.times.back() * static_cast<float>(i) / 4000.0f, method));
    const glm::vec3 out = glm::max(lo - p, glm::max(p - hi, glm::vec3(0.0f)));
    worst = std::max(worst, static_cast<double>(glm::length(out)));
  }
  return worst;
}

TEST(KeyframingStability, UnevenKeySpacingUniformCatmullRomOvershootsCentripetalStaysBounded) {
  const Scene scene = load_scene(resolve_path(kDir + "uneven_keys.json"));
  const Animation animation = prepare_animation(scene, 4).animation.animation;
  ASSERT_FALSE(animation.tracks.empty());
  const Track& track = animation.tracks.front();
  const double uniform = overshoot(track, Interpolation::CatmullRom);
  const double centripetal = overshoot(track, Interpolation::Centripetal);
  const double linear = overshoot(track, Interpolation::Linear);
  std::cout << "uneven_keys.json: leaves the keys' bounding box by " << uniform << " (uniform Catmull-Rom), "
            << centripetal << " (centripetal), " << linear << " (linear) world units\n";
  EXPECT_EQ(linear, 0.0);
  EXPECT_GT(uniform, 0.1) << "uniform Catmull-Rom overshoots on uneven spacing";
  EXPECT_LT(centripetal, 0.5 * uniform) << "the centripetal version stays closer to its keys";
  EXPECT_LT(centripetal, 0.1);
}

TEST(KeyframingStability, ZeroScaleGivesAZeroNormalMatrixAndNoNanInEitherVersion) {
  const auto module = find_module("08");
  const Scene scene = load_scene(resolve_path(kDir + "stability_scale.json"));
  const Animation animation = prepare_animation(scene, 4).animation.animation;
  const Pose pose = evaluate_pose(animation, 2.0f);  // "shrinking" at scale 0
  const glm::mat3 n = pose.nodes[0].normal;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_EQ(n[c][r], 0.0f);
  ParameterValues params(module->info().parameters);
  for (const char* t : {"0", "1.5", "2", "3.5"}) {
    params.set("time", t);
    const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
    const RenderOutput gl = render_gl(*module, scene, scene.width, scene.height, params, session());
    expect_finite_pixels(cpu.image, std::string("cpu t = ") + t);
    expect_finite_pixels(gl.image, std::string("gl t = ") + t);
    EXPECT_EQ(cpu.out_of_bounds_writes, 0u);
  }
}

TEST(KeyframingStability, StiffQuaternionScenesRenderWithoutNanInBothVersions) {
  const auto module = find_module("08");
  for (const char* name : {"stability_quaternions", "uneven_keys"}) {
    const Scene scene = load_scene(resolve_path(kDir + name + ".json"));
    ParameterValues params(module->info().parameters);
    for (const char* method : {"as_authored", "step", "linear", "catmull_rom", "centripetal", "cubic"})
      for (const char* t : {"0", "1", "2.9"}) {
        params.set("interpolation", method);
        params.set("time", t);
        expect_finite_pixels(render_cpu(*module, scene, 48, 36, params).image, name);
        expect_finite_pixels(render_gl(*module, scene, 48, 36, params, session()).image, name);
      }
    const Animation animation = prepare_animation(scene, 4).animation.animation;
    for (float t = 0; t <= 4; t += 0.05f) {
      const Pose pose = evaluate_pose(animation, t);
      for (const NodePose& p : pose.nodes)
        for (int c = 0; c < 4; ++c) ASSERT_TRUE(finite(p.world[c])) << name << " t = " << t;
    }
  }
}

TEST(KeyframingStability, AntipodalKeysInTheSceneDoNotSpin) {
  const Scene scene = load_scene(resolve_path(kDir + "stability_quaternions.json"));
  const Animation animation = prepare_animation(scene, 4).animation.animation;
  for (float t = 0; t <= 4; t += 0.25f) {
    const glm::mat4 world = evaluate_pose(animation, t).nodes[0].world;  // "antipodal": q, -q, q
    EXPECT_NEAR(world[0].x, std::cos(3.14159265f / 4), 1e-5f) << "t = " << t;
  }
}

}  // namespace
}  // namespace gfxlab

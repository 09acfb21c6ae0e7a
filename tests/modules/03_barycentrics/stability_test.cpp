// Module 03's stability suite: slivers, coordinates near 1e7, w -> 0+, w < 0, triangles wholly behind
// the camera, NaN corners. The rules: no crash, no NaN or Inf pixel, bad triangles dropped with a
// message naming them, barycentric coordinates of covered samples in [0, 1] summing to 1 within 1e-6,
// and the error against the exact image inside the documented bound.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <nlohmann/json.hpp>

#include "contracts/barycentrics.h"
#include "core/paths.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/03_barycentrics/pipeline.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using barycentrics::Interpolation;

bool all_finite(const Image& image) {
  for (const Color& c : image.pixels())
    if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a))
      return false;
  return true;
}

/// Checks every covered pixel centre of `triangle` on a width x height framebuffer: the barycentric
/// coordinates lie in [0, 1] and sum to 1 within 1e-6. Returns the number of covered samples.
std::size_t check_covered_samples(const triangles::FixedTriangle& triangle, int width, int height) {
  const triangles::TriangleSetup setup = triangles::setup_triangle(triangle, width, height);
  std::size_t covered = 0;
  if (setup.twice_area == 0) return 0;
  for (int y = setup.box.y0; y <= setup.box.y1; ++y)
    for (int x = setup.box.x0; x <= setup.box.x1; ++x) {
      const FixedPoint p = pixel_centre(x, y);
      if (!triangles::covers(triangle, p)) continue;
      ++covered;
      const glm::dvec3 l = barycentrics::barycentric(setup, p);
      for (int i = 0; i < 3; ++i) {
        EXPECT_GE(l[i], 0.0) << "pixel " << x << ", " << y;
        EXPECT_LE(l[i], 1.0) << "pixel " << x << ", " << y;
      }
      EXPECT_NEAR(l.x + l.y + l.z, 1.0, 1e-6) << "pixel " << x << ", " << y;
      for (double inv_w : {1e-6, 1.0, 1e6}) {
        const glm::dvec3 q = barycentrics::perspective_correct(l, {inv_w, 1.0, 1.0 / inv_w});
        EXPECT_NEAR(q.x + q.y + q.z, 1.0, 1e-6);
        for (int i = 0; i < 3; ++i) EXPECT_TRUE(q[i] >= -1e-12 && q[i] <= 1 + 1e-12) << q[i];
      }
    }
  return covered;
}

TEST(BarycentricsStability, SliversWithAreaNearOneMillionthOfAPixel) {
  // Twice the area in fixed point is 1 to 4 units: 1/65536 px^2 (area 7.6e-6 px^2) and up.
  std::size_t covered = 0;
  for (std::int64_t h = 1; h <= 4; ++h) {
    covered +=
        check_covered_samples({{FixedPoint{0, 0}, FixedPoint{256 * 30, h}, FixedPoint{256 * 30, 0}}}, 32, 4);
    covered +=
        check_covered_samples({{FixedPoint{-100, 0}, FixedPoint{256 * 40, 0}, FixedPoint{5000, h}}}, 48, 4);
  }
  // Long slivers through pixel centres: some samples are covered, all with valid coordinates.
  covered +=
      check_covered_samples({{FixedPoint{0, 0}, FixedPoint{256 * 30, 1}, FixedPoint{256 * 30, -1}}}, 32, 4);
  RecordProperty("covered samples", static_cast<int>(covered));
  EXPECT_GT(covered, 0u);
}

TEST(BarycentricsStability, CoordinatesNear1e7) {
  const std::int64_t big = 10'000'000LL * kFixedOne;
  // A triangle far from the origin, translated so its box is on screen: the edge values are the
  // same as at 1e7; and one 1e7 pixels across reaching over the framebuffer.
  check_covered_samples({{FixedPoint{0, 0}, FixedPoint{256 * 60, 0}, FixedPoint{0, 256 * 40}}}, 64, 48);
  const triangles::TriangleSetup far = triangles::setup_triangle(
      {{FixedPoint{big, big}, FixedPoint{big + 256 * 60, big}, FixedPoint{big, big + 256 * 40}}}, 64, 48);
  const glm::dvec3 l = barycentrics::barycentric(far, {big + 256 * 20, big + 256 * 10});
  EXPECT_NEAR(l.y, 20.0 / 60, 1e-12);
  EXPECT_NEAR(l.z, 10.0 / 40, 1e-12);
  EXPECT_NEAR(l.x + l.y + l.z, 1.0, 1e-12);
  // 4e6 pixels across (02's 64-bit edge functions hold about 2^23 pixels; the pipeline's clipping
  // to its viewport keeps window coordinates within 2^15).
  const std::int64_t across = big / 5;
  const std::size_t covered = check_covered_samples(
      {{FixedPoint{-across, -across / 2}, FixedPoint{across, -across / 2}, FixedPoint{0, across / 2}}}, 64,
      48);
  EXPECT_EQ(covered, 64u * 48u);
}

/// The CPU version of the module's pipeline on explicit clip-space triangles.
Image draw_cpu(const barycentrics::ClipScene& scene, Interpolation mode, int width, int height) {
  Framebuffer fb(width, height, false);
  for (const WindowTriangle& t : barycentrics::window_triangles(scene, mode, &barycentrics::clip_polygon))
    barycentrics::draw_triangle(t, mode, fb);
  EXPECT_EQ(fb.out_of_bounds_writes(), 0u);
  return fb.color;
}

Image draw_gl(GlSession& gl, const barycentrics::ClipScene& scene, Interpolation mode, int width,
              int height) {
  RenderTarget target(RenderTargetSpec{width, height, false, 1});
  target.bind();
  gl.program("shaders/03_barycentrics/interpolation.vert", "shaders/03_barycentrics/interpolation.frag",
             {{"INTERPOLATION", mode == Interpolation::Perspective ? "smooth" : "noperspective"}})
      .use();
  const PipelineViewport& vp = scene.viewport;
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  barycentrics::draw_clip_triangles_gl(scene.vertices);
  glUseProgram(0);
  return target.read_color();
}

ClipVertex cv(glm::vec4 p, Color c) {
  ClipVertex v;
  v.position = p;
  v.color = c;
  return v;
}

/// Extreme clip-space triangles: corners at w = 1e-9 (window coordinates near 1e8 before clipping),
/// w < 0, wholly behind the camera, 1e7-wide, a NaN corner and an infinite one.
std::vector<ClipVertex> extreme_triangles() {
  const Color r(1, 0, 0, 1), g(0, 1, 0, 1), b(0, 0, 1, 1);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  return {
      cv({-0.45f, -0.45f, 0, 1}, r),   cv({-0.05f, -0.4f, 0, 1}, g),
      cv({1e-3f, 2e-3f, 0, 1e-9f}, b),  // w -> 0+
      cv({-0.4f, -0.1f, 0, 1}, g),     cv({-0.3f, -0.05f, 0, 1}, b),
      cv({-0.2f, 0.3f, -2, -1}, r),  // w < 0
      cv({0, 0, -2, -1}, r),           cv({1, 0, -2, -1}, g),
      cv({0, 1, -3, -2}, b),  // behind
      cv({-1e7f, -0.48f, 0, 1}, r),    cv({1e7f, -0.48f, 0, 1}, g),
      cv({0, -0.44f, 0, 1}, b),  // 1e7 wide
      cv({nan, 0, 0, 1}, r),           cv({0.1f, 0, 0, 1}, g),
      cv({0, 0.1f, 0, 1}, b),  // NaN
      cv({-0.3f, -0.3f, 0, 1}, r),     cv({inf, 0, 0, 1}, g),
      cv({0, 0.1f, 0, 1}, b),  // Inf
  };
}

TEST(BarycentricsStability, ExtremeClipSpaceTrianglesMatchGlWithoutNaN) {
  const int width = 48, height = 40;
  const PipelineViewport vp = pipeline_viewport(width, height);
  StageLog log;
  const barycentrics::ClipScene scene =
      barycentrics::clip_scene(extreme_triangles(), vp, "stability test", log);
  EXPECT_EQ(scene.dropped, 2u);
  ASSERT_EQ(log.entries().size(), 2u);
  EXPECT_NE(log.entries()[0].detail.find("stability test: triangle 4"), std::string::npos)
      << log.entries()[0].detail;
  EXPECT_NE(log.entries()[1].detail.find("triangle 5"), std::string::npos) << log.entries()[1].detail;
  GlSession gl;
  for (Interpolation mode : {Interpolation::Perspective, Interpolation::ScreenSpace}) {
    const Image cpu = draw_cpu(scene, mode, width, height), glr = draw_gl(gl, scene, mode, width, height);
    EXPECT_TRUE(all_finite(cpu));
    std::size_t coverage = 0, over_two = 0, drawn = 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        int worst = 0;
        bool cpu_drawn = false, gl_drawn = false;
        for (int k = 0; k < 3; ++k) {
          const int a = quantize_channel(cpu.at(x, y)[k]), b = quantize_channel(glr.at(x, y)[k]);
          worst = std::max(worst, std::abs(a - b));
          cpu_drawn = cpu_drawn || a != 0;
          gl_drawn = gl_drawn || b != 0;
        }
        coverage += cpu_drawn != gl_drawn ? 1 : 0;
        over_two += worst > 2 ? 1 : 0;
        drawn += cpu_drawn ? 1 : 0;
      }
    const std::string name = mode == Interpolation::Perspective ? "perspective" : "screen";
    RecordProperty(name + " coverage mismatches", static_cast<int>(coverage));
    RecordProperty(name + " pixels over two steps", static_cast<int>(over_two));
    EXPECT_GT(drawn, 100u);
    EXPECT_LE(coverage, 4u) << name;
    EXPECT_LE(over_two, 4u) << name;
  }
}

TEST(BarycentricsStability, StabilitySceneRendersFiniteAndMatchesGl) {
  auto module = find_module("03");
  const Scene scene = load_scene(resolve_path("data/scenes/03_barycentrics/stability.json"));
  GlSession gl;
  for (const char* mode : {"perspective", "screen"}) {
    ParameterValues params(module->info().parameters);
    params.set("interpolation", mode);
    const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
    const RenderOutput glr = render_gl(*module, scene, scene.width, scene.height, params, gl);
    EXPECT_TRUE(all_finite(cpu.image)) << mode;
    EXPECT_EQ(cpu.out_of_bounds_writes, 0u);
    StageLog quiet;
    const std::vector<Metric> metrics =
        module->metrics(RenderRequest{scene, scene.width, scene.height, params, quiet}, cpu.image, glr.image);
    for (const Metric& m : metrics) {
      if (m.name == "coverage_mismatch_vs_gl" || m.name == "pixels_over_one_step_vs_gl") {
        EXPECT_EQ(m.value, 0) << mode << " " << m.name;
      }
    }
  }
}

TEST(BarycentricsStability, OverflowingObjectIsDroppedByName) {
  // A scale of 3e38 overflows float in the vertex stage: the triangles become non-finite and are
  // dropped with a warning naming the scene file, the object and the triangle; nothing else breaks.
  nlohmann::json doc = {
      {"size", {16, 16}},
      {"camera", {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}}},
      {"objects",
       {{{"name", "overflowing"},
         {"shape", "triangles"},
         {"positions", {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}},
         {"scale", 3e38}},
        {{"name", "fine"}, {"shape", "triangles"}, {"positions", {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}}}}}};
  const Scene scene = parse_scene(doc, "overflow.json");
  auto module = find_module("03");
  ParameterValues params(module->info().parameters);
  const RenderOutput cpu = render_cpu(*module, scene, 16, 16, params);
  EXPECT_TRUE(all_finite(cpu.image));
  bool named = false;
  for (const auto& entry : cpu.log.entries())
    named = named || entry.detail.find("overflow.json: overflowing triangle 0 skipped") != std::string::npos;
  EXPECT_TRUE(named);
  // The finite object is still drawn.
  EXPECT_NE(cpu.image.at(8, 8), scene.background);
}

TEST(BarycentricsStability, ErrorAgainstTheExactImageOnEveryBundledScene) {
  // Documented bound (README): mean absolute error against the exact image, in 8-bit steps over all
  // pixels and channels, below 0.5 for perspective-correct interpolation on every bundled scene; the
  // error comes from edge pixels whose centres the 1/256-pixel snap moves across an edge.
  auto module = find_module("03");
  ParameterValues params(module->info().parameters);
  for (const std::string& path : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(path));
    const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
    StageLog log;
    const RenderRequest request{scene, scene.width, scene.height, params, log};
    const Image truth = *find_truth("03")->image(request);
    EXPECT_TRUE(all_finite(truth)) << path;
    const Metric error = find_truth("03")->error(request, cpu.image, truth);
    RecordProperty(path + " truth error", std::to_string(error.value));
    std::cout << path << ": mean abs error against the exact image " << error.value << " " << error.unit
              << "\n";
    EXPECT_LT(error.value, 0.5) << path;
  }
}

}  // namespace
}  // namespace gfxlab

// Module 01 stability suite: stiff and extreme lines. For every CPU algorithm: no crash, no hang
// (ctest's timeout), no write outside the framebuffer, no NaN pixel, and the pixels that should be there.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <glm/geometric.hpp>

#include "contracts/dda_lines.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/registry.h"
#include "support/raster_ascii.h"

namespace gfxlab {
namespace {

struct Algorithm {
  const char* name;
  void (*draw)(const Line&, Framebuffer&);
};

class DdaLinesStability : public ::testing::TestWithParam<Algorithm> {
 protected:
  /// Draws `line` into a 64x64 framebuffer and checks the rules every case shares.
  Framebuffer draw(float x0, float y0, float x1, float y1) {
    Framebuffer fb(64, 64, false);
    GetParam().draw({{{x0, y0}, Color(1, 0.5f, 0.25f, 1)}, {{x1, y1}, Color(0, 0.5f, 1, 1)}}, fb);
    EXPECT_EQ(fb.out_of_bounds_writes(), 0u)
        << "first at (" << fb.first_out_of_bounds().value_or(std::pair{0, 0}).first << ", "
        << fb.first_out_of_bounds().value_or(std::pair{0, 0}).second << ")";
    EXPECT_FALSE(has_non_finite(fb.color));
    return fb;
  }
  static int drawn_count(const Framebuffer& fb) {
    int n = 0;
    for (const std::string& row : testing::drawn_rows(fb.color))
      for (char c : row) n += c == '#';
    return n;
  }
  static bool drawn(const Framebuffer& fb, int x, int y) { return fb.color.at(x, y) != Color(0, 0, 0, 1); }
  bool is_diamond() const { return std::string(GetParam().name) == "diamond"; }
};

TEST_P(DdaLinesStability, ZeroLengthLines) {
  for (float x : {0.0f, 0.5f, 10.25f, 63.99609375f}) {
    const Framebuffer fb = draw(x, 20.5f, x, 20.5f);
    EXPECT_EQ(drawn_count(fb), is_diamond() ? 0 : 1) << "at x = " << x;
  }
}

TEST_P(DdaLinesStability, HorizontalVerticalAndDiagonalLines) {
  EXPECT_EQ(drawn_count(draw(2.5f, 7.5f, 42.5f, 7.5f)), is_diamond() ? 40 : 41);
  EXPECT_EQ(drawn_count(draw(7.5f, 2.5f, 7.5f, 42.5f)), is_diamond() ? 40 : 41);
  const Framebuffer diagonal = draw(2.5f, 2.5f, 42.5f, 42.5f);
  EXPECT_EQ(drawn_count(diagonal), is_diamond() ? 40 : 41);
  for (int i = 2; i < 42; ++i) EXPECT_TRUE(drawn(diagonal, i, i)) << "pixel " << i;
}

TEST_P(DdaLinesStability, NearlyFlatAndNearlyVerticalSlopes) {
  const Framebuffer flat = draw(0.5f, 30.5f, 60.5f, 30.5f + 60e-6f);  // slope 1e-6
  for (int x = 0; x < 60; ++x) EXPECT_TRUE(drawn(flat, x, 30)) << "column " << x;
  EXPECT_EQ(drawn_count(flat), is_diamond() ? 60 : 61);
  const Framebuffer steep = draw(30.5f, 0.5f, 30.5f + 60e-6f, 60.5f);  // slope 1e6
  for (int y = 0; y < 60; ++y) EXPECT_TRUE(drawn(steep, 30, y)) << "row " << y;
}

TEST_P(DdaLinesStability, EndpointsABillionPixelsOffScreenAreClippedNotStepped) {
  // Would be two billion steps without clipping; ctest's timeout catches a hang.
  const Framebuffer row = draw(-1e9f, 32.5f, 1e9f, 32.5f);
  for (int x = 0; x < 64; ++x) EXPECT_TRUE(drawn(row, x, 32)) << "column " << x;
  EXPECT_EQ(drawn_count(row), 64);
  const Framebuffer diagonal = draw(-1e9f + 0.5f, -1e9f + 0.5f, 1e9f + 0.5f, 1e9f + 0.5f);
  for (int i = 0; i < 64; ++i) EXPECT_TRUE(drawn(diagonal, i, i)) << "pixel " << i;
  EXPECT_EQ(drawn_count(draw(-1e9f, -5e8f, -2e9f, 3e9f)), 0);  // wholly off screen
}

TEST_P(DdaLinesStability, SubPixelLines) {
  EXPECT_LE(drawn_count(draw(10.1f, 10.1f, 10.2f, 10.15f)), 1);
  EXPECT_LE(drawn_count(draw(10.5f, 10.5f, 10.50390625f, 10.5f)), 1);  // 1/256 of a pixel
  EXPECT_LE(drawn_count(draw(5.9f, 5.0f, 6.1f, 5.0f)), 2);
}

TEST_P(DdaLinesStability, NonFiniteEndpointsDrawNothing) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(drawn_count(draw(nan, 1, 10, 10)), 0);
  EXPECT_EQ(drawn_count(draw(1, 1, 10, nan)), 0);
  EXPECT_EQ(drawn_count(draw(-inf, 5, inf, 5)), 0);
  EXPECT_EQ(drawn_count(draw(inf, inf, inf, inf)), 0);
}

TEST_P(DdaLinesStability, LinesAlongTheFramebufferBorder) {
  const Framebuffer bottom = draw(0.5f, 0.5f, 63.5f, 0.5f);
  for (int x = 0; x < 63; ++x) EXPECT_TRUE(drawn(bottom, x, 0));
  const Framebuffer top = draw(-5.0f, 63.5f, 70.0f, 63.5f);
  for (int x = 0; x < 64; ++x) EXPECT_TRUE(drawn(top, x, 63));
  const Framebuffer right = draw(63.5f, 70.0f, 63.5f, -5.0f);
  for (int y = 1; y < 63; ++y) EXPECT_TRUE(drawn(right, 63, y));
  // Exactly on the outer edges: at most one row/column of pixels, never outside.
  draw(0.0f, 64.0f, 64.0f, 64.0f);
  draw(64.0f, 0.0f, 64.0f, 64.0f);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, DdaLinesStability,
                         ::testing::Values(Algorithm{"dda", dda_lines::draw_line_dda},
                                           Algorithm{"bresenham", dda_lines::draw_line_bresenham},
                                           Algorithm{"diamond", dda_lines::draw_line_diamond_exit}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

/// Through the module: a NaN line is skipped with a warning naming it, the other lines still draw,
/// and the GL version survives the same scene (with a billion-pixel line too).
TEST(DdaLinesModuleStability, NonFiniteLinesAreSkippedWithAWarningNamingThem) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Scene scene;
  scene.file = "stiff.json";
  scene.width = 32;
  scene.height = 32;
  const Color white(1, 1, 1, 1);
  scene.lines = {{{{2.5f, 2.5f}, white}, {{20.5f, 2.5f}, white}},
                 {{{nan, 2.5f}, white}, {{20.5f, 9.5f}, white}},
                 {{{-1e9f, 16.5f}, white}, {{1e9f, 16.5f}, white}}};
  auto module = find_module("01");
  GlSession gl;
  for (const char* algorithm : {"dda", "bresenham", "diamond"}) {
    ParameterValues params(module->info().parameters);
    params.set("algorithm", algorithm);
    const RenderOutput cpu = render_cpu(*module, scene, 32, 32, params);
    EXPECT_TRUE(cpu.log.mentions("stiff.json: lines[1] skipped")) << algorithm;
    EXPECT_FALSE(cpu.log.mentions("lines[0] skipped"));
    EXPECT_NE(cpu.image.at(10, 2), Color(0, 0, 0, 1)) << algorithm;
    EXPECT_NE(cpu.image.at(31, 16), Color(0, 0, 0, 1)) << algorithm;
    EXPECT_EQ(cpu.out_of_bounds_writes, 0u);
    const RenderOutput glr = render_gl(*module, scene, 32, 32, params, gl);
    EXPECT_TRUE(glr.log.mentions("stiff.json: lines[1] skipped"));
    EXPECT_NE(glr.image.at(10, 2), Color(0, 0, 0, 1));
    for (int x = 0; x < 32; ++x) EXPECT_NE(glr.image.at(x, 16), Color(0, 0, 0, 1)) << "GL column " << x;
  }
}

}  // namespace
}  // namespace gfxlab

namespace gfxlab {
namespace {

/// The documented error bounds (assignments/01_dda_lines/README.md), over 2,000 random lines with
/// sub-pixel endpoints: the largest distance from a drawn pixel's centre to the ideal line (infinite)
/// and to the ideal segment. With m the slope (|m| <= 1 after the octant symmetry):
///   DDA: |v - round(v)| <= 1/2 across the major axis, so <= 1/2 from the line; the end columns
///        round(u) lie up to 1/2 beyond the ends, so <= sqrt(1/2^2 + (1/2 + |m|/2)^2) <= 1.1181
///        from the segment.
///   Bresenham: DDA's bounds around the segment between the rounded endpoints, which lies within
///        sqrt(1/2) = 0.7072 of the ideal one: <= 1.2072 from the line, <= 1.8253 from the segment.
///   diamond exit: centres inside a parallelogram one pixel across the minor axis (<= 1/2 from the
///        line) whose ends move <= 1/2 along the major axis (<= 0.7072 from the segment); corners
///        snapped to 1/256 add 1/256.
TEST(DdaLinesErrorBounds, DrawnPixelsStayNearTheIdealLine) {
  struct Case {
    const char* name;
    void (*draw)(const Line&, Framebuffer&);
    double line_bound, segment_bound;
  };
  const double eps = 1e-6, snap = 1.0 / 256;
  const Case cases[] = {
      {"dda", dda_lines::draw_line_dda, 0.5 + eps, 1.1181 + eps},
      {"bresenham", dda_lines::draw_line_bresenham, 1.2072 + eps, 1.8253 + eps},
      {"diamond", dda_lines::draw_line_diamond_exit, 0.5 + snap + eps, 0.7072 + snap + eps}};
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> pos(1.0f, 63.0f);
  auto grid = [&] { return std::round(pos(rng) * 256) / 256; };
  for (const Case& c : cases) {
    double to_line = 0, to_segment = 0;
    for (int i = 0; i < 2000; ++i) {
      const glm::vec2 a(grid(), grid()), b(grid(), grid());
      Framebuffer fb(64, 64, false);
      c.draw({{a, Color(1)}, {b, Color(1)}}, fb);
      const glm::dvec2 da(a), ab = glm::dvec2(b) - da;
      const double len2 = glm::dot(ab, ab);
      if (len2 == 0) continue;
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
          if (fb.color.at(x, y) == Color(0, 0, 0, 1)) continue;
          const glm::dvec2 p(x + 0.5, y + 0.5);
          const double t = glm::dot(p - da, ab) / len2;
          to_line = std::max(to_line, glm::length(p - (da + t * ab)));
          to_segment = std::max(to_segment, glm::length(p - (da + std::clamp(t, 0.0, 1.0) * ab)));
        }
    }
    RecordProperty(std::string(c.name) + "_max_distance_to_line", std::to_string(to_line));
    RecordProperty(std::string(c.name) + "_max_distance_to_segment", std::to_string(to_segment));
    EXPECT_LE(to_line, c.line_bound) << c.name;
    EXPECT_LE(to_segment, c.segment_bound) << c.name;
    EXPECT_GT(to_line, 0.3) << c.name << ": suspiciously exact; is anything drawn?";
  }
}

}  // namespace
}  // namespace gfxlab

namespace gfxlab {
namespace {

/// Endpoints far beyond a billion pixels: the cut points land exactly on the guard band, so the
/// visible part keeps its sub-pixel position (computing p0 + t d would cancel every digit).
TEST(DdaLinesClipping, EndpointsAtTenToTheTwentyStillDrawTheVisibleRow) {
  for (auto draw :
       {dda_lines::draw_line_dda, dda_lines::draw_line_bresenham, dda_lines::draw_line_diamond_exit}) {
    Framebuffer fb(32, 32, false);
    draw({{{-1e20f, 5.0f}, Color(1)}, {{1e20f, 20.0f}, Color(1)}}, fb);
    int drawn = 0;
    for (int x = 0; x < 32; ++x) drawn += fb.color.at(x, 12) != Color(0, 0, 0, 1) ? 1 : 0;
    EXPECT_EQ(drawn, 32);
  }
}

}  // namespace
}  // namespace gfxlab

// 01.3 and 01.4: the CPU diamond-exit rule reproduces llvmpipe's GL_LINES pixel for pixel.
#include <gtest/gtest.h>

#include <random>

#include <glm/common.hpp>

#include "contracts/dda_lines.h"
#include "core/paths.h"
#include "gl/render_target.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/01_dda_lines/viewport.h"
#include "modules/registry.h"
#include "support/raster_ascii.h"

namespace gfxlab {
namespace {

constexpr int kTile = 64;  // each random line is drawn alone in a 64x64 framebuffer
constexpr int kLineCount = 10240;

float on_subpixel_grid(float v) {
  return std::round(v * 256.0f) / 256.0f;
}

/// Random lines: sub-pixel endpoints, every direction, lengths from 0 to beyond the framebuffer,
/// with exact zero-length, horizontal, vertical and 45-degree lines and endpoints on pixel centres mixed in.
std::vector<Line> random_lines(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-16.0f, kTile + 16.0f), unit(0.0f, 1.0f);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), log_length(-3.0f, 5.2f);
  std::vector<Line> lines;
  for (int i = 0; i < count; ++i) {
    Line line;
    glm::vec2 a(on_subpixel_grid(pos(rng)), on_subpixel_grid(pos(rng)));
    if (i % 17 == 0) a = glm::floor(a) + 0.5f;  // on a pixel centre
    const float length = i % 97 == 0 ? 0.0f : std::exp(log_length(rng));
    float theta = angle(rng);
    if (i % 11 == 0) theta = static_cast<float>(i % 8) * 0.78539816f;  // axis-aligned and 45 degrees
    glm::vec2 b = a + length * glm::vec2(std::cos(theta), std::sin(theta));
    if (i % 11 == 0 && i % 2 == 0)
      b = a + glm::vec2(static_cast<float>(i % 4) - 1.5f, 0.0f) * std::round(length);
    line.start = {a, Color(unit(rng), unit(rng), unit(rng), 1)};
    // Keep the end inside the guard band [-64, 128]^2 (one framebuffer beyond each side): lines
    // reaching further are cut by both versions, at float-rounded points that may differ.
    b = glm::clamp(b, glm::vec2(-static_cast<float>(kTile)), glm::vec2(2.0f * kTile));
    line.end = {glm::vec2(on_subpixel_grid(b.x), on_subpixel_grid(b.y)),
                Color(unit(rng), unit(rng), unit(rng), 1)};
    lines.push_back(line);
  }
  return lines;
}

/// Draws each line alone with the GL version (the module's viewport and program) into a 64x64
/// target and returns the images.
std::vector<Image> draw_each_gl(GlSession& gl, const std::vector<Line>& lines) {
  RenderTarget target(RenderTargetSpec{kTile, kTile, false, 1});
  target.bind();
  ShaderProgram& program = gl.program("shaders/01_dda_lines/lines.vert", "shaders/01_dda_lines/lines.frag");
  program.use();
  const LineViewport vp = line_viewport(kTile, kTile);
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glUniform2f(program.uniform("u_window_to_ndc_scale"), vp.scale[0], vp.scale[1]);
  glUniform2f(program.uniform("u_window_to_ndc_offset"), vp.offset[0], vp.offset[1]);
  glClearColor(0, 0, 0, 1);
  std::vector<Image> images;
  for (const Line& line : lines) {
    glClear(GL_COLOR_BUFFER_BIT);
    dda_lines::draw_lines_gl({line});
    images.push_back(target.read_color());
  }
  glUseProgram(0);
  return images;
}

std::string describe(const Line& l) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << l.start.position.x << ", " << l.start.position.y << ") -> (" << l.end.position.x << ", "
    << l.end.position.y << ")";
  return s.str();
}

TEST(DdaLinesGlMatch, DiamondExitMatchesLlvmpipeOnTenThousandRandomLines) {
  GlSession gl;
  const std::vector<Line> lines = random_lines(kLineCount, 2024);
  const std::size_t per_frame = 512;
  std::size_t coverage_mismatches = 0, colour_mismatches = 0, pixels_compared = 0, reported = 0;
  for (std::size_t first = 0; first < lines.size(); first += per_frame) {
    const std::vector<Line> batch(lines.begin() + first,
                                  lines.begin() + std::min(lines.size(), first + per_frame));
    const std::vector<Image> gl_tiles = draw_each_gl(gl, batch);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      Framebuffer cpu(kTile, kTile, false);
      dda_lines::draw_line_diamond_exit(batch[i], cpu);
      EXPECT_EQ(cpu.out_of_bounds_writes(), 0u) << describe(batch[i]);
      const auto want = testing::drawn_rows(gl_tiles[i]), got = testing::drawn_rows(cpu.color);
      pixels_compared += kTile * kTile;
      if (want != got) {
        ++coverage_mismatches;
        if (reported++ < 3)
          ADD_FAILURE() << "line " << first + i << " " << describe(batch[i]) << " differs from GL\n"
                        << testing::side_by_side(want, got);
        continue;
      }
      if (compare_images(cpu.color, gl_tiles[i], 1).differing_pixels != 0) ++colour_mismatches;
    }
  }
  RecordProperty("lines", static_cast<int>(lines.size()));
  RecordProperty("coverage_mismatches", static_cast<int>(coverage_mismatches));
  EXPECT_EQ(coverage_mismatches, 0u) << "of " << lines.size() << " lines";
  EXPECT_EQ(colour_mismatches, 0u) << "lines whose colours differ from GL by more than one 8-bit step";
  EXPECT_EQ(pixels_compared, static_cast<std::size_t>(kLineCount) * kTile * kTile);
}

/// Adversarial hand-picked cases: pixel centres, pixel corners, diamond tips, exact half slopes.
TEST(DdaLinesGlMatch, DiamondExitMatchesLlvmpipeOnAdversarialLines) {
  std::vector<Line> lines;
  const Color w(1, 1, 1, 1);
  auto add = [&](float x0, float y0, float x1, float y1) { lines.push_back({{{x0, y0}, w}, {{x1, y1}, w}}); };
  for (float d : {0.0f, 0.25f, 0.5f, 0.75f}) {
    add(10 + d, 10 + d, 40 + d, 10 + d);  // horizontal, on and off centres
    add(10 + d, 10 + d, 10 + d, 40 + d);  // vertical
    add(40 + d, 10 + d, 10 + d, 10 + d);  // horizontal, right to left
    add(10 + d, 40 + d, 10 + d, 10 + d);  // vertical, downwards
    add(10 + d, 10 + d, 40 + d, 40 + d);  // 45 degrees
    add(40 + d, 10 + d, 10 + d, 40 + d);  // -45 degrees
    add(10 + d, 10.5f, 40 + d, 25.5f);    // slope exactly 1/2
    add(10.5f, 10 + d, 25.5f, 40 + d);    // slope exactly 2
    add(20 + d, 20.0f, 21 + d, 20.0f);    // one pixel long along an edge between rows
    add(20.0f, 20 + d, 20.0f, 21 + d);    // one pixel long along an edge between columns
  }
  add(0, 0, 64, 64);                // pixel corners, corner to corner
  add(0.5f, 0.0f, 0.5f, 64.0f);     // along the left border
  add(63.5f, 64.0f, 63.5f, 0.0f);   // along the right border
  add(0, 0.5f, 64, 0.5f);           // along the bottom border
  add(-10, 63.5f, 80, 63.5f);       // along the top border, from outside to outside
  add(32, 32, 32.00390625f, 32);    // 1/256 of a pixel long
  add(32.5f, 32.0f, 33.0f, 32.5f);  // diamond tip to diamond tip
  GlSession gl;
  const std::vector<Image> tiles = draw_each_gl(gl, lines);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    Framebuffer cpu(kTile, kTile, false);
    dda_lines::draw_line_diamond_exit(lines[i], cpu);
    const auto want = testing::drawn_rows(tiles[i]), got = testing::drawn_rows(cpu.color);
    EXPECT_EQ(want, got) << describe(lines[i]) << "\n" << testing::side_by_side(want, got);
  }
}

/// Every bundled scene: `compare --set algorithm=diamond --tolerance 1` finds no differing pixel.
TEST(DdaLinesGlMatch, DiamondExitMatchesGlOnEveryBundledScene) {
  auto module = find_module("01");
  ParameterValues params(module->info().parameters);
  params.set("algorithm", "diamond");
  GlSession gl;
  for (const std::string& path : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(path));
    const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
    const RenderOutput glr = render_gl(*module, scene, scene.width, scene.height, params, gl);
    const ImageDiff diff = compare_images(cpu.image, glr.image, 1);
    EXPECT_EQ(diff.differing_pixels, 0u)
        << path << "\n"
        << testing::side_by_side(testing::drawn_rows(glr.image, scene.background),
                                 testing::drawn_rows(cpu.image, scene.background));
  }
}

}  // namespace
}  // namespace gfxlab

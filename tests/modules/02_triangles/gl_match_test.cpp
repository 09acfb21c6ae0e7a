// 02.3 - 02.5: the CPU rasterizer reproduces llvmpipe's coverage sample for sample: every bundled
// scene at 1, 4 and 16 samples per pixel, ten thousand random triangles, and adversarial cases.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "contracts/triangles.h"
#include "core/paths.h"
#include "geometry/clip.h"
#include "geometry/pipeline.h"
#include "gl/render_target.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/02_triangles/scene.h"
#include "modules/registry.h"
#include "support/raster_ascii.h"

namespace gfxlab {
namespace {

constexpr int kTile = 64;        // each random triangle is drawn alone in a 64x64 framebuffer region
constexpr int kTilesAcross = 8;  // 8 x 8 regions per render
#if defined(GFXLAB_SANITIZER_BUILD)
constexpr int kRandomCount = 2048;  // fewer under the sanitizers (10-20x slower); gfxlab_full_size_tests
#else                               // runs the full count in the Release build (tests/CMakeLists.txt)
constexpr int kRandomCount = 10240;  // at 1 spp; half as many at 4 and at 16
#endif

/// A triangle in window coordinates on the 1/256 grid.
struct WindowTri {
  glm::vec2 c[3];
};

std::string describe(const WindowTri& t) {
  std::ostringstream s;
  s.precision(10);
  for (int k = 0; k < 3; ++k) s << (k ? ", " : "") << "(" << t.c[k].x << ", " << t.c[k].y << ")";
  return s.str();
}

float on_grid(float v) {
  return std::round(v * 256.0f) / 256.0f;
}

/// Per pixel, how many of its samples the CPU rasterizer (the reference solution) covers.
std::vector<int> cpu_counts(const WindowTri& t, int samples) {
  SampleBuffer buffer(kTile, kTile, samples, Color(0, 0, 0, 1));
  // As the module does: the clip coordinates GL gets, back through the viewport in llvmpipe's order.
  const PipelineViewport vp = pipeline_viewport(kTile, kTile);
  triangles::FixedTriangle f;
  for (int k = 0; k < 3; ++k) {
    ClipVertex v;
    v.position = window_to_pipeline_clip(t.c[k], 0.0f, vp);
    const WindowVertex w = to_window(v, vp);
    f.corners[k] = to_fixed(glm::vec2(w.position.x, w.position.y));
  }
  triangles::draw_triangle(triangles::setup_triangle(f, kTile, kTile), sample_pattern(samples),
                           Color(1, 1, 1, 1), buffer);
  std::vector<int> counts(kTile * kTile, 0);
  for (int y = 0; y < kTile; ++y)
    for (int x = 0; x < kTile; ++x)
      for (int s = 0; s < samples; ++s) counts[y * kTile + x] += buffer.at(x, y, s) == Color(1, 1, 1, 1);
  return counts;
}

/// Per triangle and pixel, how many samples llvmpipe covers: each triangle drawn alone, white on
/// black, into its own 64x64 region of one target (scissored, the region's own pipeline viewport),
/// through the module's program and the reference draw_triangles_gl. 16 samples: 4x MSAA at twice
/// the size, as the module renders it.
std::vector<std::vector<int>> gl_counts(GlSession& gl, const std::vector<WindowTri>& list, int samples) {
  const int scale = samples == 16 ? 2 : 1, msaa = samples == 1 ? 1 : 4;
  const int region = kTile * scale, size = region * kTilesAcross;
  RenderTarget target(RenderTargetSpec{size, size, false, msaa});
  ShaderProgram& program =
      gl.program("shaders/02_triangles/triangles.vert", "shaders/02_triangles/triangles.frag");
  const PipelineViewport tile_vp = pipeline_viewport(kTile, kTile);
  const PipelineViewport region_vp = pipeline_viewport(region, region);
  std::vector<std::vector<int>> out;
  const std::size_t per_frame = kTilesAcross * kTilesAcross;
  for (std::size_t first = 0; first < list.size(); first += per_frame) {
    target.bind();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    program.use();
    glEnable(GL_SCISSOR_TEST);
    const std::size_t n = std::min(per_frame, list.size() - first);
    for (std::size_t k = 0; k < n; ++k) {
      const int rx = static_cast<int>(k % kTilesAcross) * region,
                ry = static_cast<int>(k / kTilesAcross) * region;
      glViewport(rx + region_vp.x, ry + region_vp.y, region_vp.width, region_vp.height);
      glScissor(rx, ry, region, region);
      std::vector<glm::vec2> positions;
      for (const glm::vec2& c : list[first + k].c) {
        const glm::vec4 clip = window_to_pipeline_clip(c, 0.0f, tile_vp);
        positions.emplace_back(clip.x, clip.y);
      }
      triangles::draw_triangles_gl(positions, std::vector<Color>(3, Color(1, 1, 1, 1)), {0, 1, 2});
    }
    glDisable(GL_SCISSOR_TEST);
    glUseProgram(0);
    const Image image = target.read_color();
    for (std::size_t k = 0; k < n; ++k) {
      const int rx = static_cast<int>(k % kTilesAcross) * region,
                ry = static_cast<int>(k / kTilesAcross) * region;
      std::vector<int> counts(kTile * kTile, 0);
      for (int y = 0; y < region; ++y)
        for (int x = 0; x < region; ++x)
          counts[(y / scale) * kTile + x / scale] +=
              static_cast<int>(std::lround(image.at(rx + x, ry + y).r * static_cast<float>(msaa)));
      out.push_back(std::move(counts));
    }
  }
  return out;
}

/// Rows of a count image: '.' none, '#' all samples, digits in between (capped at 9).
std::vector<std::string> count_rows(const std::vector<int>& counts, int samples) {
  std::vector<std::string> rows;
  for (int y = kTile - 1; y >= 0; --y) {
    std::string row;
    for (int x = 0; x < kTile; ++x) {
      const int c = counts[y * kTile + x];
      row += c == 0 ? '.' : c == samples ? '#' : static_cast<char>('0' + std::min(c, 9));
    }
    rows.push_back(row);
  }
  return rows;
}

/// Compares the CPU's and llvmpipe's counts for every triangle; returns how many differ.
std::size_t mismatches(GlSession& gl, const std::vector<WindowTri>& list, int samples, int report = 3) {
  const auto gl_all = gl_counts(gl, list, samples);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::vector<int> cpu = cpu_counts(list[i], samples);
    if (cpu == gl_all[i]) continue;
    if (static_cast<int>(differ++) < report)
      ADD_FAILURE() << samples << " spp: triangle " << i << " " << describe(list[i]) << " differs from GL\n"
                    << testing::side_by_side(count_rows(gl_all[i], samples), count_rows(cpu, samples));
  }
  return differ;
}

/// Random triangles: corners on the 1/256 grid, sizes from 1/20 of a pixel to beyond the 64x64
/// framebuffer (inside the guard band [-64, 128]^2), both windings, with corners on pixel centres
/// and horizontal and vertical edges mixed in.
std::vector<WindowTri> random_triangles(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-16.0f, kTile + 16.0f), unit(-1.0f, 1.0f), log_size(-3.0f, 5.3f);
  std::vector<WindowTri> out;
  for (int i = 0; i < count; ++i) {
    const glm::vec2 centre(pos(rng), pos(rng));
    const float size = std::exp(log_size(rng));
    WindowTri t;
    for (glm::vec2& c : t.c) {
      c = centre + size * glm::vec2(unit(rng), unit(rng));
      if (i % 5 == 0) c = glm::round(c * 2.0f) * 0.5f;  // on pixel corners and centres' lattice
      if (i % 13 == 0) c = glm::floor(c) + 0.5f;        // on pixel centres
      c = glm::clamp(c, glm::vec2(-static_cast<float>(kTile)), glm::vec2(2.0f * kTile));
      c = glm::vec2(on_grid(c.x), on_grid(c.y));
    }
    if (i % 7 == 0) t.c[1].y = t.c[0].y;  // a horizontal edge
    if (i % 7 == 3) t.c[2].x = t.c[1].x;  // a vertical edge
    out.push_back(t);
  }
  return out;
}

TEST(TrianglesGlMatch, TenThousandRandomTrianglesAtOneSample) {
  GlSession gl;
  const auto list = random_triangles(kRandomCount, 2026);
  const std::size_t differ = mismatches(gl, list, 1);
  RecordProperty("triangles", static_cast<int>(list.size()));
  RecordProperty("mismatches", static_cast<int>(differ));
  std::printf("random triangles, 1 spp: %zu of %zu differ from llvmpipe\n", differ, list.size());
  EXPECT_EQ(differ, 0u) << "of " << list.size();
}

TEST(TrianglesGlMatch, FiveThousandRandomTrianglesAtFourAndAtSixteenSamples) {
  GlSession gl;
  for (int samples : {4, 16}) {
    const auto list = random_triangles(kRandomCount / 2, 77 + static_cast<unsigned>(samples));
    const std::size_t differ = mismatches(gl, list, samples);
    std::printf("random triangles, %d spp: %zu of %zu differ from llvmpipe\n", samples, differ, list.size());
    EXPECT_EQ(differ, 0u) << samples << " spp, of " << list.size();
  }
}

/// Corners off the 1/256 grid (as modules 03 and 04 produce them), many exactly half-way between two
/// grid points: the CPU's snapping (to_fixed) must round them as llvmpipe does.
TEST(TrianglesGlMatch, OffGridCornersSnapAsLlvmpipe) {
  std::vector<WindowTri> list = random_triangles(2048, 99);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> nudge(0, 3);
  for (WindowTri& t : list)
    for (glm::vec2& c : t.c) {
      // 1/512 puts the corner exactly half-way; 1/1024 and 3/1024 a quarter off either way.
      const float offsets[4] = {1.0f / 512.0f, 1.0f / 1024.0f, 3.0f / 1024.0f, -1.0f / 512.0f};
      c += glm::vec2(offsets[nudge(rng)], offsets[nudge(rng)]);
      // Stay inside the guard band: beyond it GL clips the triangle itself.
      c = glm::clamp(c, glm::vec2(-static_cast<float>(kTile)), glm::vec2(2.0f * kTile));
    }
  GlSession gl;
  for (int samples : {1, 4}) {
    const std::size_t differ = mismatches(gl, list, samples);
    std::printf("off-grid corners, %d spp: %zu of %zu triangles differ from llvmpipe\n", samples, differ,
                list.size());
    EXPECT_EQ(differ, 0u) << samples << " spp";
  }
}

/// Fans and grids of shared edges, corners exactly on pixel centres and corners, horizontal and
/// vertical edges, each triangle alone.
TEST(TrianglesGlMatch, AdversarialTriangles) {
  std::vector<WindowTri> list;
  auto add = [&](glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    list.push_back({{a, b, c}});
    list.push_back({{a, c, b}});  // the other winding
  };
  for (float d : {0.0f, 0.5f, 0.25f, 1.0f / 256.0f}) {
    const glm::vec2 o(20.0f + d, 20.0f + d);
    for (int k = 0; k < 16; ++k) {  // a fan of 16 around o, corners on the half-pixel lattice
      const float a0 = 0.3926991f * static_cast<float>(k), a1 = 0.3926991f * static_cast<float>(k + 1);
      const glm::vec2 p0 = o + glm::round(glm::vec2(std::cos(a0), std::sin(a0)) * 30.0f) * 0.5f;
      const glm::vec2 p1 = o + glm::round(glm::vec2(std::cos(a1), std::sin(a1)) * 30.0f) * 0.5f;
      add(o, p0, p1);
    }
    for (int j = 0; j < 3; ++j)  // grid cells with horizontal and vertical edges
      for (int i = 0; i < 3; ++i) {
        const glm::vec2 a = o + glm::vec2(static_cast<float>(i) * 7.0f, static_cast<float>(j) * 5.0f),
                        c = a + glm::vec2(7.0f, 5.0f);
        add(a, glm::vec2(c.x, a.y), c);
        add(a, c, glm::vec2(a.x, c.y));
      }
  }
  add({0.5f, 0.5f}, {63.5f, 0.5f}, {0.5f, 63.5f});      // along the bottom and left borders
  add({63.5f, 63.5f}, {0.5f, 63.5f}, {63.5f, 0.5f});    // along the top and right borders
  add({0, 0}, {64, 0}, {0, 64});                        // pixel corners
  add({-64, -64}, {128, -64}, {32, 128});               // the whole guard band
  add({10.5f, 10.5f}, {11.5f, 10.5f}, {10.5f, 11.5f});  // one pixel
  add({30.5f, 30.5f}, {30.5f + 1 / 256.0f, 30.5f}, {30.5f, 30.5f + 1 / 256.0f});  // 1/256 of a pixel
  add({5.5f, 5.5f}, {60.5f, 6.5f}, {5.5f, 5.5f + 1 / 256.0f});                    // a sliver
  GlSession gl;
  for (int samples : {1, 4, 16}) EXPECT_EQ(mismatches(gl, list, samples, 5), 0u) << samples << " spp";
}

/// Every bundled scene through the module, CPU against GL: at 1 sample the same pixels drawn and
/// every colour within one step; at 4 and 16 samples every resolved pixel within one step.
TEST(TrianglesGlMatch, BundledScenesAtEverySampleRate) {
  auto module = find_module("02");
  GlSession gl;
  for (const std::string& path : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(path));
    for (const char* samples : {"1", "4", "16"}) {
      ParameterValues params(module->info().parameters);
      params.set("samples", samples);
      const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
      const RenderOutput gpu = render_gl(*module, scene, scene.width, scene.height, params, gl);
      const auto want = testing::drawn_rows(gpu.image, scene.background);
      const auto got = testing::drawn_rows(cpu.image, scene.background);
      std::size_t coverage = 0;
      for (std::size_t r = 0; r < want.size(); ++r)
        for (std::size_t c = 0; c < want[r].size(); ++c) coverage += want[r][c] != got[r][c];
      const ImageDiff diff = compare_images(cpu.image, gpu.image, 1);
      std::printf("%s, %s spp: %zu coverage mismatches, %zu pixels over 1 step\n", scene.name.c_str(),
                  samples, coverage, diff.differing_pixels);
      EXPECT_EQ(coverage, 0u) << path << " at " << samples << " spp";
      EXPECT_EQ(diff.differing_pixels, 0u) << path << " at " << samples << " spp: pixels over one step";
    }
  }
}

/// The sample counts llvmpipe offers, and its 4x sample positions against sample_pattern(4).
TEST(TrianglesGlMatch, LlvmpipeSampleCountsAndFourSamplePositions) {
  GlSession gl;
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  std::ostringstream offered;
  for (int asked = 1; asked <= max_samples; ++asked) {
    GLuint rb = 0;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, asked, GL_RGBA8, 8, 8);
    GLint got = 0;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &got);
    offered << " " << asked << "->" << got;
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glDeleteRenderbuffers(1, &rb);
  }
  std::printf("GL_MAX_SAMPLES = %d; samples asked->given:%s\n", max_samples, offered.str().c_str());
  RecordProperty("max_samples", max_samples);
  EXPECT_GE(max_samples, 4);

  RenderTarget target(RenderTargetSpec{8, 8, false, 4});
  target.bind();
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  ASSERT_EQ(samples, 4);
  const SamplePattern pattern = sample_pattern(4);
  for (int s = 0; s < 4; ++s) {
    GLfloat position[2] = {0, 0};
    glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(s), position);
    std::printf("llvmpipe 4x sample %d: (%g, %g)\n", s, position[0], position[1]);
    EXPECT_FLOAT_EQ(position[0], (static_cast<float>(pattern.offsets[s].x) + 128.0f) / 256.0f)
        << "sample " << s;
    EXPECT_FLOAT_EQ(position[1], (static_cast<float>(pattern.offsets[s].y) + 128.0f) / 256.0f)
        << "sample " << s;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace
}  // namespace gfxlab

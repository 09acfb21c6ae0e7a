// Module 01 — DDA lines: throughput of the three CPU line algorithms and of the GL version.
//
// Batches of kBatch random lines (fixed seed, endpoints on the 1/256-pixel grid, every direction,
// entirely inside a 256x256 framebuffer), short (about 4 px) and long (about 200 px):
//   cpu/<algorithm>/<length>      draw_line_dda / _bresenham / _diamond_exit, the batch once per iteration
//   gl/draw/<length>              draw_lines_gl + glFinish (includes the vertex upload, see below)
//   gl/draw+readback/<length>     the same plus RenderTarget::read_color()
//   module/cpu/<algorithm>/star   render_cpu on data/scenes/01_dda_lines/star.json (whole module path)
//   module/gl/star                render_gl on the same scene
// items_per_second is lines per second; pixels_per_second counts the pixels the algorithm draws
// (measured once per batch, each line alone in a scratch framebuffer; GL draws exactly the
// diamond-exit pixels, see tests/modules/01_dda_lines/gl_match_test.cpp, so GL uses those counts).
//
// Run: build/bench/dda_lines_bench [--benchmark_filter=cpu/] [--benchmark_min_time=0.2]
#include <benchmark/benchmark.h>

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "contracts/dda_lines.h"
#include "core/paths.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/01_dda_lines/viewport.h"
#include "modules/registry.h"
#include "scene/scene.h"

namespace gfxlab {
namespace {

constexpr int kSize = 256;         // framebuffer / render target is kSize x kSize
constexpr int kBatch = 1024;       // lines per iteration
constexpr unsigned kSeed = 20240;  // fixed: every run draws the same lines
constexpr float kShortLength = 4.0f;
constexpr float kLongLength = 200.0f;
const Color kBackground(0, 0, 0, 1);

using DrawLine = void (*)(const Line&, Framebuffer&);

struct Algorithm {
  const char* name;
  DrawLine draw;
};

const Algorithm kAlgorithms[] = {
    {"dda", &dda_lines::draw_line_dda},
    {"bresenham", &dda_lines::draw_line_bresenham},
    {"diamond", &dda_lines::draw_line_diamond_exit},
};

struct Length {
  const char* name;
  float pixels;
  unsigned seed;
};

const Length kLengths[] = {{"short", kShortLength, kSeed}, {"long", kLongLength, kSeed + 1}};

float on_subpixel_grid(float v) {
  return std::round(v * 256.0f) / 256.0f;
}

/// kBatch lines of the given length in uniformly random directions, both endpoints inside
/// [1, kSize - 1]^2 and on the 1/256 grid. Colours are never the background (so pixels can be counted).
std::vector<Line> random_lines(float length, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), channel(0.25f, 1.0f), unit(0.0f, 1.0f);
  const float lo = 1.0f, hi = static_cast<float>(kSize) - 1.0f;
  std::vector<Line> lines;
  lines.reserve(kBatch);
  for (int i = 0; i < kBatch; ++i) {
    const float theta = angle(rng);
    const float dx = length * std::cos(theta), dy = length * std::sin(theta);
    // The start is chosen so that start + (dx, dy) stays inside as well.
    const float x_min = std::max(lo, lo - dx), x_max = std::min(hi, hi - dx);
    const float y_min = std::max(lo, lo - dy), y_max = std::min(hi, hi - dy);
    const float x0 = on_subpixel_grid(x_min + (x_max - x_min) * unit(rng));
    const float y0 = on_subpixel_grid(y_min + (y_max - y_min) * unit(rng));
    const float x1 = std::clamp(on_subpixel_grid(x0 + dx), lo, hi);
    const float y1 = std::clamp(on_subpixel_grid(y0 + dy), lo, hi);
    Line line;
    line.start = {{x0, y0}, Color(channel(rng), channel(rng), channel(rng), 1)};
    line.end = {{x1, y1}, Color(channel(rng), channel(rng), channel(rng), 1)};
    lines.push_back(line);
  }
  return lines;
}

/// The batch for `length`, generated on first use and the same for every benchmark that draws it.
const std::vector<Line>& batch(const Length& length) {
  static std::map<const Length*, std::vector<Line>> batches;
  auto it = batches.find(&length);
  if (it == batches.end()) it = batches.emplace(&length, random_lines(length.pixels, length.seed)).first;
  return it->second;
}

/// The number of pixels `draw` writes for the batch, each line counted alone (overlaps count twice,
/// as they are drawn twice). Only the line's bounding box (plus a margin) is scanned and reset.
std::size_t pixels_drawn(DrawLine draw, const std::vector<Line>& lines) {
  Framebuffer scratch(kSize, kSize, false, kBackground);
  std::size_t total = 0;
  for (const Line& line : lines) {
    draw(line, scratch);
    const auto lo = [](float a, float b) {
      return std::max(0, static_cast<int>(std::floor(std::min(a, b))) - 2);
    };
    const auto hi = [](float a, float b) {
      return std::min(kSize - 1, static_cast<int>(std::floor(std::max(a, b))) + 2);
    };
    const glm::vec2 a = line.start.position, b = line.end.position;
    for (int y = lo(a.y, b.y); y <= hi(a.y, b.y); ++y)
      for (int x = lo(a.x, b.x); x <= hi(a.x, b.x); ++x) {
        if (scratch.color.at(x, y) != kBackground) ++total;
        scratch.color.at(x, y) = kBackground;
      }
  }
  return total;
}

void set_rates(benchmark::State& state, std::size_t lines, std::size_t pixels) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(lines));
  state.counters["pixels_per_second"] = benchmark::Counter(
      static_cast<double>(pixels) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["px_per_line"] = static_cast<double>(pixels) / static_cast<double>(lines);
}

// ---- CPU algorithms -------------------------------------------------------------------------------

void bm_cpu_lines(benchmark::State& state, const Algorithm& algorithm, const Length& length) {
  const std::vector<Line>& lines = batch(length);
  const std::size_t pixels = pixels_drawn(algorithm.draw, lines);
  // One framebuffer for the whole run; later iterations draw over earlier ones (no clear is timed).
  Framebuffer framebuffer(kSize, kSize, false, kBackground);
  for (auto _ : state) {
    for (const Line& line : lines) algorithm.draw(line, framebuffer);
    const Color* data = framebuffer.color.pixels().data();
    benchmark::DoNotOptimize(data);
    benchmark::ClobberMemory();
  }
  if (framebuffer.out_of_bounds_writes() != 0) state.SkipWithError("out-of-bounds writes");
  set_rates(state, lines.size(), pixels);
}

// ---- GL -------------------------------------------------------------------------------------------

/// One headless OSMesa (llvmpipe) session for every GL benchmark; made on first use, released in main
/// before exit so the context outlives nothing that needs it.
std::unique_ptr<GlSession> g_session;

GlSession& session() {
  if (!g_session) g_session = std::make_unique<GlSession>();
  g_session->context().make_current();
  return *g_session;
}

/// The module's GL set-up for a kSize x kSize target (as DdaLinesModule::render_gl does it): bound
/// target, lines program, the power-of-two viewport past the framebuffer and its uniforms.
void set_up_lines_program(GlSession& gl, const RenderTarget& target) {
  target.bind();
  ShaderProgram& program = gl.program("shaders/01_dda_lines/lines.vert", "shaders/01_dda_lines/lines.frag");
  program.use();
  GLint max_dims[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_dims);
  const LineViewport vp = line_viewport(kSize, kSize, std::min(max_dims[0], max_dims[1]));
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glUniform2f(program.uniform("u_window_to_ndc_scale"), vp.scale[0], vp.scale[1]);
  glUniform2f(program.uniform("u_window_to_ndc_offset"), vp.offset[0], vp.offset[1]);
  glDisable(GL_DEPTH_TEST);
  glClearColor(kBackground.r, kBackground.g, kBackground.b, kBackground.a);
  glClear(GL_COLOR_BUFFER_BIT);
}

/// The GL version on the same batch. Each iteration's time includes what draw_lines_gl does every
/// call: building the interleaved vertex array on the CPU, creating the VAO and VBO, uploading the
/// vertices (glBufferData), drawing, deleting them, and glFinish waiting for llvmpipe to rasterise.
/// With `read_back`, RenderTarget::read_color() (glReadPixels into an Image) as well.
void bm_gl_lines(benchmark::State& state, const Length& length, bool read_back) {
  const std::vector<Line>& lines = batch(length);
  const std::size_t pixels = pixels_drawn(&dda_lines::draw_line_diamond_exit, lines);
  GlSession& gl = session();
  RenderTarget target(RenderTargetSpec{kSize, kSize, false, 1});
  set_up_lines_program(gl, target);
  glFinish();
  for (auto _ : state) {
    dda_lines::draw_lines_gl(lines);
    glFinish();
    if (read_back) {
      Image image = target.read_color();
      const Color* data = image.pixels().data();
      benchmark::DoNotOptimize(data);
      benchmark::ClobberMemory();
    }
  }
  glUseProgram(0);
  if (glGetError() != GL_NO_ERROR) state.SkipWithError("GL error");
  set_rates(state, lines.size(), pixels);
  // Untimed check that the pixel counts apply: GL's image is the diamond-exit rule's for the batch.
  const Image drawn = target.read_color();
  Framebuffer cpu(kSize, kSize, false, kBackground);
  for (const Line& line : lines) dda_lines::draw_line_diamond_exit(line, cpu);
  std::size_t mismatches = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      if ((drawn.at(x, y) != kBackground) != (cpu.color.at(x, y) != kBackground)) ++mismatches;
  state.counters["coverage_mismatch_vs_diamond"] = static_cast<double>(mismatches);
}

// ---- the whole module -----------------------------------------------------------------------------

const Scene& star_scene() {
  static const Scene scene = load_scene(resolve_path("data/scenes/01_dda_lines/star.json"));
  return scene;
}

/// render_cpu: framebuffer allocation and clear, preparing (snapping) the scene's lines, drawing them.
void bm_module_cpu(benchmark::State& state, const std::string& algorithm) {
  auto module = find_module("01");
  ParameterValues params(module->info().parameters);
  params.set("algorithm", algorithm);
  const Scene& scene = star_scene();
  for (auto _ : state) {
    RenderOutput out = render_cpu(*module, scene, scene.width, scene.height, params);
    const Color* data = out.image.pixels().data();
    benchmark::DoNotOptimize(data);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(scene.lines.size()));
}

/// render_gl: render target creation, clear, the module's set-up and draw_lines_gl, glFinish and the
/// read-back into an Image (render_gl always reads back).
void bm_module_gl(benchmark::State& state) {
  auto module = find_module("01");
  const ParameterValues params(module->info().parameters);
  const Scene& scene = star_scene();
  GlSession& gl = session();
  for (auto _ : state) {
    RenderOutput out = render_gl(*module, scene, scene.width, scene.height, params, gl);
    const Color* data = out.image.pixels().data();
    benchmark::DoNotOptimize(data);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(scene.lines.size()));
}

/// Every benchmark is timed and rated by wall-clock time: llvmpipe rasterises on its own threads
/// while the calling thread waits in glFinish, so CPU time would flatter GL; the CPU benchmarks use
/// the same clock so that GL vs CPU ratios compare like with like.
void register_benchmarks() {
  const auto add = [](const std::string& name, auto fn) {
    benchmark::RegisterBenchmark(name.c_str(), fn)->UseRealTime();
  };
  for (const Algorithm& algorithm : kAlgorithms)
    for (const Length& length : kLengths)
      add("cpu/" + std::string(algorithm.name) + "/" + length.name,
          [&algorithm, &length](benchmark::State& state) { bm_cpu_lines(state, algorithm, length); });
  for (const Length& length : kLengths) {
    add("gl/draw/" + std::string(length.name),
        [&length](benchmark::State& state) { bm_gl_lines(state, length, false); });
    add("gl/draw+readback/" + std::string(length.name),
        [&length](benchmark::State& state) { bm_gl_lines(state, length, true); });
  }
  for (const Algorithm& algorithm : kAlgorithms) {
    const std::string name = algorithm.name;
    add("module/cpu/" + name + "/star", [name](benchmark::State& state) { bm_module_cpu(state, name); });
  }
  add("module/gl/star", [](benchmark::State& state) { bm_module_gl(state); });
}

}  // namespace
}  // namespace gfxlab

int main(int argc, char** argv) {
  gfxlab::register_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    benchmark::RunSpecifiedBenchmarks();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dda_lines_bench: %s\n", e.what());
    benchmark::Shutdown();
    return 1;
  }
  benchmark::Shutdown();
  gfxlab::g_session.reset();
  return 0;
}

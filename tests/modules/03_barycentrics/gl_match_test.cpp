// 03.2-03.5: the CPU version against llvmpipe, on every bundled scene in both interpolation modes and
// on random triangles crossing the near plane and the eye plane (w = 0).
#include <gtest/gtest.h>

#include <glad/gl.h>

#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "contracts/barycentrics.h"
#include "core/paths.h"
#include "geometry/polygon_clip.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/03_barycentrics/pipeline.h"
#include "modules/03_barycentrics/truth.h"
#include "modules/registry.h"
#include "support/raster_ascii.h"

namespace gfxlab {
namespace {

using barycentrics::Interpolation;

constexpr int kTile = 48;

/// Largest channel difference of a pixel, in 8-bit steps.
int pixel_difference(const Image& a, const Image& b, int x, int y) {
  int worst = 0;
  for (int k = 0; k < 4; ++k)
    worst = std::max(worst,
                     std::abs(int{quantize_channel(a.at(x, y)[k])} - int{quantize_channel(b.at(x, y)[k])}));
  return worst;
}

struct Difference {
  std::size_t coverage = 0;  ///< pixels drawn by one version only
  std::size_t over_one = 0;  ///< pixels with a channel more than one 8-bit step apart
  std::size_t over_two = 0;
  int largest = 0;
};

Difference difference(const Image& cpu, const Image& gl, const Color& background) {
  Difference d;
  const auto cpu_rows = testing::drawn_rows(cpu, background), gl_rows = testing::drawn_rows(gl, background);
  for (std::size_t r = 0; r < cpu_rows.size(); ++r)
    for (std::size_t c = 0; c < cpu_rows[r].size(); ++c)
      d.coverage += cpu_rows[r][c] != gl_rows[r][c] ? 1 : 0;
  for (int y = 0; y < cpu.height(); ++y)
    for (int x = 0; x < cpu.width(); ++x) {
      const int diff = pixel_difference(cpu, gl, x, y);
      d.over_one += diff > 1 ? 1 : 0;
      d.over_two += diff > 2 ? 1 : 0;
      d.largest = std::max(d.largest, diff);
    }
  return d;
}

/// Every bundled scene in both modes: the same pixels drawn, colours within one 8-bit step.
TEST(BarycentricsGlMatch, EveryBundledSceneInBothModes) {
  auto module = find_module("03");
  GlSession gl;
  for (const std::string mode : {"perspective", "screen"}) {
    ParameterValues params(module->info().parameters);
    params.set("interpolation", mode);
    for (const std::string& path : module->info().scenes) {
      const Scene scene = load_scene(resolve_path(path));
      const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
      const RenderOutput glr = render_gl(*module, scene, scene.width, scene.height, params, gl);
      const Difference d = difference(cpu.image, glr.image, scene.background);
      RecordProperty(path + " " + mode + " over_one_step", static_cast<int>(d.over_one));
      EXPECT_EQ(d.coverage, 0u) << path << " (" << mode << ")\n"
                                << testing::side_by_side(testing::drawn_rows(glr.image, scene.background),
                                                         testing::drawn_rows(cpu.image, scene.background));
      EXPECT_EQ(d.over_one, 0u) << path << " (" << mode << "): largest difference " << d.largest << " steps";
    }
  }
}

/// A float perspective camera's clip space for a kTile x kTile framebuffer, re-expressed for the
/// pipeline viewport, as vertex_stage computes it.
glm::vec4 clip_of(glm::vec3 eye_space, const PipelineViewport& vp) {
  const glm::mat4 projection = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 20.0f);
  return to_pipeline_clip(projection * glm::vec4(eye_space, 1.0f), vp);
}

/// Random triangles with corners in front of the camera, between the eye and the near plane, and
/// behind the eye (w < 0): most cross the near plane, many cross w = 0.
std::vector<ClipVertex> crossing_triangles(int count, unsigned seed, const PipelineViewport& vp) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(-3, 3), depth(-8, 2), unit(0, 1);
  std::vector<ClipVertex> vertices;
  for (int i = 0; i < 3 * count; ++i) {
    ClipVertex v;
    v.position = clip_of({xy(rng), xy(rng), depth(rng)}, vp);
    v.color = Color(unit(rng), unit(rng), unit(rng), 1);
    vertices.push_back(v);
  }
  return vertices;
}

/// The GL version's pipeline for given clip-space triangles, each alone in its own tile.
std::vector<Image> draw_each_gl(GlSession& gl, const std::vector<ClipVertex>& vertices, Interpolation mode,
                                const PipelineViewport& vp) {
  RenderTarget target(RenderTargetSpec{kTile, kTile, false, 1});
  target.bind();
  const std::string qualifier = mode == Interpolation::Perspective ? "smooth" : "noperspective";
  gl.program("shaders/03_barycentrics/interpolation.vert", "shaders/03_barycentrics/interpolation.frag",
             {{"INTERPOLATION", qualifier}})
      .use();
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glClearColor(0, 0, 0, 1);
  std::vector<Image> images;
  for (std::size_t t = 0; t < vertices.size() / 3; ++t) {
    glClear(GL_COLOR_BUFFER_BIT);
    barycentrics::draw_clip_triangles_gl({vertices[3 * t], vertices[3 * t + 1], vertices[3 * t + 2]});
    images.push_back(target.read_color());
  }
  glUseProgram(0);
  return images;
}

Image draw_cpu(const std::array<ClipVertex, 3>& triangle, Interpolation mode, const PipelineViewport& vp,
               barycentrics::ClipFunction clip) {
  Framebuffer fb(kTile, kTile, false);
  std::vector<WindowTriangle> window;
  barycentrics::window_triangles(triangle, 0, vp, mode, clip, window);
  for (const WindowTriangle& t : window) barycentrics::draw_triangle(t, mode, fb);
  return fb.color;
}

/// The textbook crossing rule: t = d_v / (d_v - d_next) measured from the edge's first corner v.
ClipPolygon clip_from_first_corner(const ClipPolygon& polygon, glm::vec4 plane) {
  return clip_to_plane(polygon, plane, CrossingRule::FromFirstCorner);
}

/// 2,000 random triangles across the near plane and w = 0, alone in a 48x48 tile, both modes: with
/// Mesa's crossing rule the CPU draws GL's pixels (a handful may differ where a clipped corner's
/// float rounding moves an edge across a pixel centre); colours stay within a few steps.
TEST(BarycentricsGlMatch, RandomTrianglesAcrossTheNearPlaneAndTheEyePlane) {
  const PipelineViewport vp = pipeline_viewport(kTile, kTile);
  const std::vector<ClipVertex> vertices = crossing_triangles(2000, 303, vp);
  GlSession gl;
  for (Interpolation mode : {Interpolation::Perspective, Interpolation::ScreenSpace}) {
    const std::vector<Image> gl_tiles = draw_each_gl(gl, vertices, mode, vp);
    Difference mesa_rule, first_corner_rule;
    std::size_t tiles_over_one = 0, tiles_over_two = 0, drawn = 0;
    for (std::size_t t = 0; t < gl_tiles.size(); ++t) {
      const std::array<ClipVertex, 3> triangle = {vertices[3 * t], vertices[3 * t + 1], vertices[3 * t + 2]};
      const Image cpu = draw_cpu(triangle, mode, vp, &barycentrics::clip_polygon);
      const Difference d = difference(cpu, gl_tiles[t], Color(0, 0, 0, 1));
      const Difference f =
          difference(draw_cpu(triangle, mode, vp, &clip_from_first_corner), gl_tiles[t], Color(0, 0, 0, 1));
      mesa_rule.coverage += d.coverage, mesa_rule.over_one += d.over_one, mesa_rule.over_two += d.over_two;
      mesa_rule.largest = std::max(mesa_rule.largest, d.largest);
      first_corner_rule.coverage += f.coverage, first_corner_rule.over_one += f.over_one;
      tiles_over_one += d.over_one > 0 ? 1 : 0;
      tiles_over_two += d.over_two > 0 ? 1 : 0;
      drawn += testing::drawn_rows(gl_tiles[t], Color(0, 0, 0, 1)) != testing::drawn_rows(Image(kTile, kTile))
                   ? 1
                   : 0;
    }
    const std::string name = mode == Interpolation::Perspective ? "perspective" : "screen";
    RecordProperty(name + " tiles drawn", static_cast<int>(drawn));
    RecordProperty(name + " coverage mismatches (Mesa rule)", static_cast<int>(mesa_rule.coverage));
    RecordProperty(name + " coverage mismatches (first-corner rule)",
                   static_cast<int>(first_corner_rule.coverage));
    RecordProperty(name + " pixels over one step", static_cast<int>(mesa_rule.over_one));
    RecordProperty(name + " pixels over two steps", static_cast<int>(mesa_rule.over_two));
    std::cout << name << ": " << drawn << " of " << gl_tiles.size() << " tiles drawn; coverage mismatches "
              << mesa_rule.coverage << " (Mesa's rule) vs " << first_corner_rule.coverage
              << " (first-corner rule); pixels over one step " << mesa_rule.over_one << " (first-corner rule "
              << first_corner_rule.over_one << "), over two " << mesa_rule.over_two << ", largest "
              << mesa_rule.largest << " steps, tiles with a pixel over one step " << tiles_over_one
              << ", over two " << tiles_over_two << "\n";
    EXPECT_GT(drawn, 1000u);
    EXPECT_LE(mesa_rule.coverage, first_corner_rule.coverage);
    EXPECT_LE(mesa_rule.coverage, 5u) << "of " << 2000 * kTile * kTile << " pixels";
    // Perspective: no pixel more than two steps off. Screen space: GL's noperspective colours for
    // triangles that cross w = 0 and also need the viewport-side clip can differ (1 of 2,000 here).
    EXPECT_LE(tiles_over_two, mode == Interpolation::Perspective ? 0u : 2u);
  }
}

}  // namespace
}  // namespace gfxlab

// The software pipeline of modules 05+ (modules/software_pipeline/pipeline.h): with the colour as its one
// varying and a fragment shader that returns it, it must draw what module 04's own CPU version draws
// (same clipping, coverage, depth test, perspective-correct colour), and its extras (culling,
// non-finite corners, varyings at other pixels) must behave as documented.
#include "modules/software_pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/paths.h"
#include "image/compare.h"
#include "module_api/render.h"
#include "modules/04_zbuffer/pipeline.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

/// Every vertex of the scene's objects through module 04's vertex stage, colour as varying 0.
struct Prepared {
  std::vector<software::Vertex> vertices;
  std::vector<std::uint32_t> indices;
  PipelineViewport viewport;
};

Prepared prepare(const Scene& scene, int width, int height) {
  StageLog log;
  const zbuffer::DepthSetup setup = zbuffer::depth_setup(DepthFormat::Unorm24, zbuffer::DepthCompare::Less);
  const zbuffer::PreparedScene prepared = zbuffer::prepare_scene(scene, width, height, setup, nullptr, log);
  Prepared out;
  out.viewport = prepared.viewport;
  for (const ClipVertex& v : prepared.mesh.vertices) {
    software::Vertex s;
    s.clip = v.position;
    s.varyings[0] = v.color;
    out.vertices.push_back(s);
  }
  out.indices = prepared.drawable;
  return out;
}

Color colour_of(const software::Fragment& f) {
  return f.varyings[0];
}

/// The scene through the software pipeline with its colours as the one varying, as module 04 draws it.
software::DrawStats draw_coloured(const Scene& scene, Framebuffer& framebuffer) {
  const Prepared p = prepare(scene, framebuffer.width(), framebuffer.height());
  software::DrawSettings settings;
  settings.varying_count = 1;
  software::DrawStats stats;
  software::draw(p.vertices, p.indices, p.viewport, settings, colour_of, framebuffer, &stats);
  return stats;
}

TEST(SoftwarePipeline, DrawsWhatModule04Draws) {
  for (const char* name : {"interpenetrating", "cyclic", "far_range"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(resolve_path(std::string("data/scenes/04_zbuffer/") + name + ".json"));
    const int w = scene.width, h = scene.height;
    const std::unique_ptr<Module> zbuffer = find_module("04");
    ParameterValues params(zbuffer->info().parameters);
    const RenderOutput reference = render_cpu(*zbuffer, scene, w, h, params);

    Framebuffer framebuffer(w, h, true, scene.background);
    const software::DrawStats stats = draw_coloured(scene, framebuffer);
    EXPECT_GT(stats.fragments, 0u);
    const ImageDiff diff = compare_images(reference.image, framebuffer.color, 1);
    EXPECT_EQ(diff.differing_pixels, 0u) << stats.describe();
  }
}

/// One CCW (front-facing) and one CW (back-facing) triangle side by side, in window pixels.
std::vector<software::Vertex> two_triangles(const PipelineViewport& vp) {
  auto at = [&](float x, float y, Color c) {
    software::Vertex v;
    v.clip = window_to_pipeline_clip({x, y}, 0, vp);
    v.varyings[0] = c;
    return v;
  };
  const Color red(1, 0, 0, 1), green(0, 1, 0, 1);
  return {at(2, 2, red),    at(14, 2, red),    at(2, 14, red),
          at(18, 2, green), at(18, 14, green), at(30, 2, green)};
}

// A depth pass (07's shadow map) stores exactly the depths a shaded draw stores, in a framebuffer
// without colour, and never runs the fragment shader.
TEST(SoftwarePipeline, DepthOnlyDrawStoresTheShadedDrawsDepthsWithoutShading) {
  for (const char* name : {"interpenetrating", "cyclic", "far_range"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(resolve_path(std::string("data/scenes/04_zbuffer/") + name + ".json"));
    const int w = scene.width, h = scene.height;
    const Prepared p = prepare(scene, w, h);
    software::DrawSettings settings;
    settings.varying_count = 1;
    Framebuffer shaded(w, h, true, scene.background);
    software::DrawStats shaded_stats;
    software::draw(p.vertices, p.indices, p.viewport, settings, colour_of, shaded, &shaded_stats);

    Framebuffer depth_only = Framebuffer::depth_only(w, h);
    ASSERT_FALSE(depth_only.has_color());
    EXPECT_EQ(depth_only.width(), w);
    EXPECT_EQ(depth_only.height(), h);
    std::size_t shader_calls = 0;
    software::DrawStats depth_stats;
    software::draw(
        p.vertices, p.indices, p.viewport, settings,
        [&](const software::Fragment& f) {
          ++shader_calls;
          return colour_of(f);
        },
        depth_only, &depth_stats);
    EXPECT_EQ(shader_calls, 0u);
    EXPECT_EQ(depth_stats.fragments, shaded_stats.fragments);
    EXPECT_EQ(depth_stats.depth_failed, shaded_stats.depth_failed);
    std::size_t differing = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) differing += depth_only.depth->at(x, y) != shaded.depth->at(x, y) ? 1 : 0;
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(depth_stats.fragments, 0u);
  }
}

// The step-through's z-test rejections (WriteLog): module 04's CPU version recorded gives one
// DepthRejected write for every fragment the software pipeline's own depth test fails on the same
// scene, and the replay of every write is still the image.
TEST(SoftwarePipeline, Module04sRecordedDepthRejectionsAreTheFragmentsThatFailTheDepthTest) {
  for (const char* name : {"interpenetrating", "cyclic"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_scene(resolve_path(std::string("data/scenes/04_zbuffer/") + name + ".json"));
    const int w = scene.width, h = scene.height;
    const std::unique_ptr<Module> zbuffer = find_module("04");
    ParameterValues params(zbuffer->info().parameters);
    const RenderOutput recorded = render_cpu(*zbuffer, scene, w, h, params, nullptr, true);
    std::size_t rejected = 0, pixels = 0;
    for (const PixelWrite& write : recorded.writes) {
      rejected += write.kind == WriteKind::DepthRejected ? 1 : 0;
      pixels += write.kind == WriteKind::Pixel ? 1 : 0;
    }
    Framebuffer framebuffer(w, h, true, scene.background);
    const software::DrawStats stats = draw_coloured(scene, framebuffer);
    EXPECT_GT(rejected, 0u);
    EXPECT_EQ(rejected, stats.depth_failed);
    EXPECT_EQ(pixels, stats.fragments);
    const Image replayed =
        replay_writes(Image(w, h, scene.background), recorded.writes, recorded.writes.size());
    EXPECT_EQ(compare_images(replayed, recorded.image, 1).differing_pixels, 0u);
  }
}

TEST(SoftwarePipeline, CullsByWindingAndReportsFacing) {
  const PipelineViewport vp = pipeline_viewport(32, 16);
  const std::vector<software::Vertex> vertices = two_triangles(vp);
  for (software::Culling culling :
       {software::Culling::None, software::Culling::Back, software::Culling::Front}) {
    Framebuffer fb(32, 16, true);
    software::DrawSettings settings;
    settings.culling = culling;
    software::DrawStats stats;
    std::size_t front = 0, back = 0;
    software::draw(
        vertices, {0, 1, 2, 3, 4, 5}, vp, settings,
        [&](const software::Fragment& f) {
          (f.front_facing ? front : back) += 1;
          return f.varyings[0];
        },
        fb, &stats);
    EXPECT_EQ(stats.culled, culling == software::Culling::None ? 0u : 1u);
    EXPECT_EQ(front > 0, culling != software::Culling::Front);
    EXPECT_EQ(back > 0, culling != software::Culling::Back);
  }
}

TEST(SoftwarePipeline, DropsNonFiniteCornersAndCountsThem) {
  const PipelineViewport vp = pipeline_viewport(32, 16);
  std::vector<software::Vertex> vertices = two_triangles(vp);
  vertices[1].varyings[0].g = std::numeric_limits<float>::quiet_NaN();
  vertices[4].clip.x = std::numeric_limits<float>::infinity();
  Framebuffer fb(32, 16, true);
  software::DrawStats stats;
  software::draw(vertices, {0, 1, 2, 3, 4, 5}, vp, {}, colour_of, fb, &stats);
  EXPECT_EQ(stats.dropped_non_finite, 2u);
  EXPECT_EQ(stats.fragments, 0u);
}

TEST(SoftwarePipeline, VaryingsAtNeighbouringPixelsFollowTheTrianglesPlane) {
  // A varying equal to the window x coordinate (w = 1, so perspective-correct is linear): at pixel
  // (x, y) it is x + 0.5, also one pixel outside the triangle, as GL's helper pixels extrapolate.
  const PipelineViewport vp = pipeline_viewport(32, 16);
  auto at = [&](float x, float y) {
    software::Vertex v;
    v.clip = window_to_pipeline_clip({x, y}, 0, vp);
    v.varyings[0] = glm::vec4(x, y, 0, 1);
    return v;
  };
  Framebuffer fb(32, 16, true);
  double worst = 0;
  software::draw(
      {at(1, 1), at(30, 1), at(1, 15)}, {0, 1, 2}, vp, {},
      [&](const software::Fragment& f) {
        const software::Varyings right = f.raster->varyings_at(f.x + 1, f.y);
        const software::Varyings up = f.raster->varyings_at(f.x, f.y + 1);
        worst = std::max({worst, std::abs(f.varyings[0].x - (f.x + 0.5)), std::abs(right[0].x - (f.x + 1.5)),
                          std::abs(up[0].y - (f.y + 1.5))});
        return Color(1, 1, 1, 1);
      },
      fb);
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace gfxlab
